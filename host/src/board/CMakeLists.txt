# The board session: protocol v1 over a serial port.
add_library(scanhost_board STATIC board_line.cpp board_client.cpp)
target_include_directories(scanhost_board PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_board PUBLIC scanhost_serial scanner_protocol scanhost_util)
