# Serial ports: libserialport for real ones, termios for pseudo-terminals.
pkg_check_modules(LIBSERIALPORT REQUIRED IMPORTED_TARGET libserialport)
add_library(scanhost_serial STATIC serial_port.cpp pty_port.cpp)
target_include_directories(scanhost_serial PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_serial PUBLIC PkgConfig::LIBSERIALPORT)
