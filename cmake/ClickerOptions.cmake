# Interface targets that carry the project's compile policy. Every target links
# clicker::warnings (PRIVATE), so the policy lives in one place.
add_library(clicker_warnings INTERFACE)
add_library(clicker::warnings ALIAS clicker_warnings)
target_compile_options(clicker_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast
  -Wcast-align -Woverloaded-virtual -Wformat=2
  -Wimplicit-fallthrough
  # GCC 12 reports false -Wrestrict hits inside std::string (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>
  # In a unity build a test file's fixture in an anonymous namespace is no
  # longer in the main file, which GCC reports for every TEST_F.
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<BOOL:${CMAKE_UNITY_BUILD}>>:-Wno-subobject-linkage>)

# Sanitizers are global for a sanitizer build: mixing instrumented and plain
# objects in one binary gives false reports.
if(CLICKER_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
