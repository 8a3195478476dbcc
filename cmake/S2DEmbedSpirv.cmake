# Turns one .spv file into a C++ source defining s2d::shaders::<IDENT>_module.
file(READ "${SPV}" hex HEX)
string(LENGTH "${hex}" hex_len)
math(EXPR rem "${hex_len} % 8")
if(NOT rem EQUAL 0 OR hex_len EQUAL 0)
  message(FATAL_ERROR "${SPV}: not a whole number of 32-bit words")
endif()
# SPIR-V words are little-endian on disk: byte-swap each 8-hex-digit group into a uint32 literal.
string(REGEX REPLACE "(..)(..)(..)(..)" "0x\\4\\3\\2\\1u," words "${hex}")
string(REGEX REPLACE "((0x[0-9a-f]+u,){8})" "\\1\n    " words "${words}")
file(WRITE "${OUT}" "// Generated from ${MODULE}.spv by cmake/S2DEmbedSpirv.cmake. Do not edit.
#include \"shaders/registry.h\"
namespace s2d::shaders {
static const uint32_t ${IDENT}_words[] = {
    ${words}
};
extern const Module ${IDENT}_module;
const Module ${IDENT}_module{\"${MODULE}\", ${IDENT}_words};
}  // namespace s2d::shaders
")
