# Run at build time: writes a C++ file that holds every migration's SQL text.
# Inputs: OUTPUT (the .cpp to write), DIR (migrations/), FILES (names, in order).
set(body "")
foreach(name ${FILES})
  file(READ "${DIR}/${name}" sql)
  string(REGEX MATCH "^[0-9]+" number "${name}")
  math(EXPR version "${number}")
  string(APPEND body "        {${version}, \"${name}\", R\"clicker_sql(${sql})clicker_sql\"},\n")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from migrations/ by cmake/EmbedMigrations.cmake. Do not edit.
#include \"server/storage/migrations.hpp\"

namespace clicker::storage {

const std::vector<Migration>& embedded_migrations()
{
    static const std::vector<Migration> migrations{
${body}    };
    return migrations;
}

} // namespace clicker::storage
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
