adit_add_test(test_core_document
  SOURCES document_test.cpp undo_stack_test.cpp commands_test.cpp document_model_test.cpp level_plan_entries_test.cpp
  LIBRARIES adit_core)
