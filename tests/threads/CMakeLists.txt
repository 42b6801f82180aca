# Readers of one arrangement on many threads at once: their own executable, so that the
# ThreadSanitizer stage of scripts/test.sh builds only this and the libraries.
add_executable(arcsweep_thread_tests ../main.cpp test_threads.cpp)
target_link_libraries(arcsweep_thread_tests PRIVATE arcsweep::kernel arcsweep::arrangement Catch2::Catch2 arcsweep_warnings)
target_include_directories(arcsweep_thread_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
add_test(NAME threads COMMAND arcsweep_thread_tests)
set_tests_properties(threads PROPERTIES LABELS threads)
