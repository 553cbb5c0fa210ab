# Writes OUTPUT, a C++ file defining grf::view::viewPage() as the bytes of INPUT (the page is
# compiled in: the server needs no file at run time). Bytes, not a string literal: the page is
# longer than the 64 KiB a literal is guaranteed to hold (-Woverlength-strings).
file(READ "${INPUT}" hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR bytes "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," body "${hex}")
string(REGEX REPLACE "(('\\\\x[0-9a-f][0-9a-f]',){24})" "\\1\n" body "${body}")
file(WRITE "${OUTPUT}.tmp"
  "// Generated from view/web/view.html by view/embed_page.cmake: do not edit.\n"
  "#include <string>\n\n#include \"view_server.hpp\"\n\n"
  "namespace grf::view {\n\nnamespace {\nconstexpr char kPage[${bytes}] = {\n${body}\n};\n}  // namespace\n\n"
  "const std::string& viewPage() {\n  static const std::string page(kPage, sizeof(kPage));\n  return page;\n}\n\n"
  "}  // namespace grf::view\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
