# Run as `cmake -DINPUT=... -DOUTPUT=... -DSYMBOL=... -P embed.cmake`: writes
# OUTPUT, a C++ file defining `std::string_view SYMBOL()` in
# alphadecomp::detail that returns INPUT's bytes exactly. Bytes rather than a
# raw string literal, so that no text in INPUT can end the literal early.
file(READ ${INPUT} hex HEX)
string(LENGTH "${hex}" hex_length)
math(EXPR size "${hex_length} / 2")
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
# Sixteen bytes a line keeps the file readable and the compiler's lines short.
string(REGEX REPLACE "(('[^']+',){16})" "\\1\n  " bytes "${bytes}")
get_filename_component(name ${INPUT} NAME)
file(WRITE ${OUTPUT}.tmp "// Generated from ${name} by cmake/embed.cmake; edit ${name} instead.
#include <string_view>

namespace alphadecomp::detail {

std::string_view ${SYMBOL}() {
  static constexpr char bytes[${size} + 1] = {
  ${bytes}'\\0'};
  return {bytes, ${size}};
}

}  // namespace alphadecomp::detail
")
# Only a changed page rewrites the file, so that nothing else recompiles.
configure_file(${OUTPUT}.tmp ${OUTPUT} COPYONLY)
file(REMOVE ${OUTPUT}.tmp)
