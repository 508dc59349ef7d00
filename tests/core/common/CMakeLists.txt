# Tests of cpp/common/.
dancevo_test(common_tests LIBRARIES dancevo_common SOURCES atomic_file_test.cpp json_reader_test.cpp
                                           reuse_pool_test.cpp)
