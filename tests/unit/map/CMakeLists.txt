mrpb_add_test(map_io_test SOURCES map_io_test.cpp)
