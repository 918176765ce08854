# The catalogue reader on small files and on the real ToC2ME catalogue
# (read from /work/shared when present), and the built plugin loaded. The
# plugin also passes `adit conformance` (tests/host/core/conformance) with
# its built-in samples, and below with the real catalogue as a sample.
adit_add_test(catalogue_import_test
  SOURCES catalogue_reader_test.cpp malformed_test.cpp real_catalogue_test.cpp plugin_load_test.cpp
  LIBRARIES adit_catalogue_formats Adit::viz ${CMAKE_DL_LIBS})
add_dependencies(catalogue_import_test catalogue_import)
# loaded_plugin.h: the plugin-load fixture in tests/plugins.
target_include_directories(catalogue_import_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)

set(toc2me /work/shared/data/seismic/ToC2ME-Eaton2018/Catalog_Eaton2018_SRL.csv)
add_test(NAME "conformance: catalogue_import with the ToC2ME catalogue"
         COMMAND sh -c "if [ ! -f '${toc2me}' ]; then echo 'skipped: ${toc2me} is absent'; exit 77; fi; exec \"$0\" conformance \"$1\" --sample '${toc2me}'"
                 $<TARGET_FILE:adit> $<TARGET_FILE:catalogue_import>)
set_tests_properties("conformance: catalogue_import with the ToC2ME catalogue" PROPERTIES SKIP_RETURN_CODE 77)

# Kept results off, as for the Catch tests (tests/CMakeLists.txt).
adit_tests_without_kept_results()
