# docs/MODEL.md against the code (test_model_doc.sh).
TEST_SCRIPTS += tests/docs/test_model_doc.sh
