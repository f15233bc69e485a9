# The tests of the test support itself.
asymov_add_test(support_run_program_test SOURCES run_program_test.cpp)
