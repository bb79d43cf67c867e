# Programs that generate documents from the library (not installed).
#   output_md: docs/output.md from the result schema. `make output-doc`
#   rewrites the committed file; the test docs_output checks it is current.
add_executable(output_md output_md.c)
target_link_libraries(output_md PRIVATE viscodea_static)
target_compile_options(output_md PRIVATE ${VISCODEA_WARNINGS})
add_custom_target(output_doc
  COMMAND output_md ${PROJECT_SOURCE_DIR}/docs/output.md
  COMMENT "docs/output.md from the result schema"
  VERBATIM)
if(VISCODEA_BUILD_TESTS)
  add_test(NAME docs_output
    COMMAND bash -c "\"$1\" | diff -u \"$2\" - || { echo 'docs/output.md is not what the schema says: make output-doc'; exit 1; }"
            _ $<TARGET_FILE:output_md> ${PROJECT_SOURCE_DIR}/docs/output.md)
endif()
