# Writes OUTPUT: a C++ file holding the text of every GLSL source under ROOT (kernels,
# common and shared files, by path relative to ROOT), and a SHA-256 of them all, so that
# kernels can be compiled at load time (engine/vk/shader_compiler.h) without the source tree.
file(GLOB_RECURSE files RELATIVE "${ROOT}" "${ROOT}/*.comp" "${ROOT}/*.glsl" "${ROOT}/*.h")
list(SORT files)
set(body "")
set(all "")
foreach(f ${files})
  file(READ "${ROOT}/${f}" content)
  string(APPEND all "${f}\n${content}\n")
  string(APPEND body "    {\"${f}\", R\"lantern_embed(${content})lantern_embed\"},\n")
endforeach()
string(SHA256 tree_hash "${all}")
list(LENGTH files count)
file(WRITE "${OUTPUT}.tmp"
  "// Generated from ${ROOT} by cmake/embed_shader_sources.cmake; do not edit.\n"
  "#include \"vk/embedded_shaders.h\"\n"
  "namespace lantern::vk {\n"
  "const EmbeddedShaderFile embedded_shader_files[] = {\n${body}};\n"
  "const size_t embedded_shader_file_count = ${count};\n"
  "const char* const embedded_shader_tree_hash = \"${tree_hash}\";\n"
  "}\n")
file(RENAME "${OUTPUT}.tmp" "${OUTPUT}")
