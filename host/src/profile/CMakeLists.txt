# The machine profile (mechanics/profile/turntable.toml) and the firmware defaults made from it.
find_package(tomlplusplus CONFIG REQUIRED)
add_library(scanhost_profile STATIC machine_profile.cpp)
target_include_directories(scanhost_profile PUBLIC ${SCANHOST_SRC})
target_link_libraries(scanhost_profile PUBLIC tomlplusplus::tomlplusplus)

# The firmware's defaults come from the machine profile: one source, two consumers.
add_executable(make-machine-defaults make_machine_defaults.cpp)
target_link_libraries(make-machine-defaults PRIVATE scanhost_profile)
add_custom_command(OUTPUT ${MACHINE_DEFAULTS_DIR}/machine_defaults.h
  COMMAND ${CMAKE_COMMAND} -E make_directory ${MACHINE_DEFAULTS_DIR}
  COMMAND make-machine-defaults ${MACHINE_PROFILE} ${MACHINE_DEFAULTS_DIR}/machine_defaults.h
  DEPENDS make-machine-defaults ${MACHINE_PROFILE}
  COMMENT "machine_defaults.h from ${MACHINE_PROFILE}")
add_custom_target(machine-defaults DEPENDS ${MACHINE_DEFAULTS_DIR}/machine_defaults.h)
