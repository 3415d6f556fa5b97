# hardpoint_embed(TARGET NAMESPACE FILE...): compiles the files (text: scripts, pages) into
# TARGET as `std::string_view NAMESPACE::asset(std::string_view name)`, looked up by file
# name (empty for an unknown one). The source is regenerated when a file changes.
function(hardpoint_embed target namespace)
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${target}_assets.cpp)
  set(files)
  foreach(f ${ARGN})
    list(APPEND files ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
  string(REPLACE ";" "|" packed "${files}")
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -DOUT=${out} -DNAMESPACE=${namespace} "-DFILES=${packed}"
            -P ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    DEPENDS ${files} ${PROJECT_SOURCE_DIR}/cmake/embed_files.cmake
    COMMENT "Embedding ${ARGN} into ${target}"
    VERBATIM)
  target_sources(${target} PRIVATE ${out})
  # Raw strings longer than the 64 kB a compiler must accept: GCC and Clang take them.
  set_source_files_properties(${out} PROPERTIES COMPILE_OPTIONS -Wno-overlength-strings)
endfunction()
