# An out-of-tree geometry plugin, built against the installed SDK (cmake/install.cmake) as an
# external project would, selected by name from a vehicle file and run through `mav alloc`.
add_test(NAME out_of_tree_geometry_plugin
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_plugin_test.sh
          ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/out_of_tree_geometry $<TARGET_FILE:mav>)
set_tests_properties(out_of_tree_geometry_plugin PROPERTIES TIMEOUT 600)

# The whole install on its own: both out-of-tree examples (geometry, component) built against it, and a short
# lockstep flight with the installed mav that has both in the loop (install_test.sh says what is checked).
add_test(NAME installed_mav_flies_out_of_tree_plugins
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR} 150)
set_tests_properties(installed_mav_flies_out_of_tree_plugins PROPERTIES TIMEOUT 600
  ENVIRONMENT "MAVSTACK_SANITIZE=${MAVSTACK_SANITIZE}")

# `mav alloc` on the shipped FireFly: rotor 1 lost leaves roll, pitch and thrust (yaw one-sided).
set(mav $<TARGET_FILE:mav>)
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/../cli/expect.sh)
set(firefly ${MAVSTACK_SOURCE_DIR}/deploy/vehicles/firefly.yaml)
add_test(NAME mav_alloc_firefly_rotor_lost
  COMMAND ${mav} alloc ${firefly} --accel 0 0 0 --thrust 9.81 --failed 1 --json)
set_tests_properties(mav_alloc_firefly_rotor_lost PROPERTIES
  PASS_REGULAR_EXPRESSION "\"attainable_axes\": \\[\"roll\", \"pitch\", \"thrust\"\\]")
add_test(NAME mav_alloc_table COMMAND ${mav} alloc ${firefly} --accel 1 0 0 --thrust 9.81)
set_tests_properties(mav_alloc_table PROPERTIES PASS_REGULAR_EXPRESSION "saturated: no")
# Bad arguments and bad rotor numbers: exit 2 with the usage.
add_test(NAME mav_alloc_bad_arguments
  COMMAND ${expect} 2 "mav alloc: --accel needs 3 numbers" -- ${mav} alloc ${firefly} --accel 1 2)
add_test(NAME mav_alloc_bad_failed_rotor
  COMMAND ${expect} 2 "mav alloc: --failed: rotor 7 does not exist ('hexa_x' has rotors 1 to 6)"
          -- ${mav} alloc ${firefly} --accel 0 0 0 --thrust 9.81 --failed 7)
