# Toolchain for the ATmega328P (Arduino UNO) with Debian's gcc-avr 5.4 and avr-libc.
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR avr)
set(AVR_MCU atmega328p)
set(AVR_F_CPU 16000000UL)

find_program(CMAKE_C_COMPILER avr-gcc REQUIRED)
find_program(CMAKE_CXX_COMPILER avr-g++ REQUIRED)
find_program(AVR_OBJCOPY avr-objcopy REQUIRED)
find_program(AVR_SIZE avr-size REQUIRED)

set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)

# -flto lets the core's ISR bodies inline into the vectors: fewer registers saved per interrupt.
set(AVR_FLAGS "-mmcu=${AVR_MCU} -DF_CPU=${AVR_F_CPU} -ffunction-sections -fdata-sections -flto")
set(CMAKE_C_FLAGS_INIT "${AVR_FLAGS}")
# No exceptions, RTTI or thread-safe statics: avr-libc has no C++ runtime.
set(CMAKE_CXX_FLAGS_INIT "${AVR_FLAGS} -fno-exceptions -fno-rtti -fno-threadsafe-statics")
set(CMAKE_EXE_LINKER_FLAGS_INIT "-mmcu=${AVR_MCU} -Os -flto -Wl,--gc-sections")
