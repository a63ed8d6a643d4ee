# The wire protocol shared by firmware and host. Built here for the host; the firmware's own
# cross build compiles the same sources. C++14 and no standard C++ headers, for avr-g++ 5.4.
set(PROTOCOL_SOURCES
  src/protocol/codes.cpp
  src/protocol/crc8.cpp
  src/protocol/fixed.cpp
  src/protocol/line.cpp)
add_library(scanner_protocol STATIC ${PROTOCOL_SOURCES})
target_include_directories(scanner_protocol PUBLIC src)
set_target_properties(scanner_protocol PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
