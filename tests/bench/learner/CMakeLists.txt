foreach(area cleanup planning sabl speed burlap2015 replay language
             chase sokoban bandit shaping baselines trainers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
