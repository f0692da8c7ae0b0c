# safire's command-line tests (beside the library-level tests in tests/safire*): the wiring of
# the subcommands, their exit status and messages.
include(${PROJECT_SOURCE_DIR}/cmake/CohesiveCliTest.cmake)
set(_scenes ${PROJECT_SOURCE_DIR}/examples/safire/scenes)

# The thesis' step gives a pair contact only ~3.6 steps (issue 5; Mikami 1998, Eq. 3.19 with
# the reduced mass), and the scene's accepted unstable step is reported as a warning.
cohesive_add_cli_test(NAME safire_check_thesis_step
                      MATCH "steps_per_pair_contact +3\\.5[89].*warning: time.step"
                      COMMAND $<TARGET_FILE:safire> check ${_scenes}/default.toml)
cohesive_add_cli_test(NAME safire_missing_scene_is_an_error EXIT 2
                      MATCH "cannot read scene file"
                      COMMAND $<TARGET_FILE:safire> check ${_scenes}/no_such_scene.toml)
cohesive_add_cli_test(NAME safire_unknown_subcommand_is_an_error EXIT 2
                      COMMAND $<TARGET_FILE:safire> fluidise ${_scenes}/default.toml)

# A restarted run continues bit for bit: `dem`, and `run` and `umf` with their gas beside the
# particles; `run` with time averages from 0.005 s, every third gas step, whose sums the
# checkpoint at 0.02 s carries.
foreach(command dem run umf)
    set(_gas "")
    if(command STREQUAL "run")
        string(CONCAT _gas "-DGAS=[gas]\ncells = [5, 11]\ninlet = \"distributor\"\n"
                      "superficial_velocity = 1.2\nstep_ratio = 10\ncoupling = \"lagged\"\n"
                      "[gas.averages]\nfrom = 0.005\nevery = 3\n")
    elseif(command STREQUAL "umf") # umf_test.cmake's experiment, which finds a u_mf
        string(CONCAT _gas "-DGAS=[gas]\ncells = [5, 11]\ninlet = \"distributor\"\n"
                      "superficial_velocity = 1.2\n[gas.umf]\nstart_velocity = 1.2\nhold = 0.1\n"
                      "ramp = 0.6\n")
    endif()
    add_test(NAME safire_${command}_restart_continues_bit_for_bit
             COMMAND ${CMAKE_COMMAND} -DSAFIRE=$<TARGET_FILE:safire>
                     -DSCENE=${_scenes}/short_wet.toml -DSUBCOMMAND=${command} "${_gas}"
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/restart_test_${command} -P
                     ${CMAKE_CURRENT_LIST_DIR}/restart_test.cmake)
    set_tests_properties(safire_${command}_restart_continues_bit_for_bit PROPERTIES LABELS "cli")
endforeach()

add_test(NAME safire_umf_reports_u_mf_and_the_liquid_conserved
         COMMAND ${CMAKE_COMMAND} -DSAFIRE=$<TARGET_FILE:safire> -DSCENE=${_scenes}/short_wet.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/umf_test -P
                 ${CMAKE_CURRENT_LIST_DIR}/umf_test.cmake)
set_tests_properties(safire_umf_reports_u_mf_and_the_liquid_conserved PROPERTIES LABELS "cli")

# `safire run` of a wet and of a sintering bed, each on a porous plate: every output, and the
# series' liquid (conserved) or necks (grown).
foreach(bridge liquid solid)
    if(bridge STREQUAL "liquid")
        set(_args -DSCENE=${_scenes}/short_wet.toml -DDURATION=0.1 "-DCELLS=5, 11"
                  -DVELOCITY=1.2)
    else()
        # 0.005005 s: past a whole number of gas steps (1e-5 s), so the tenth row falls due.
        set(_args -DSCENE=${_scenes}/short_solid.toml -DDURATION=0.005005 "-DCELLS=4, 8"
                  -DVELOCITY=0.26)
    endif()
    add_test(NAME safire_run_leaves_its_outputs_${bridge}
             COMMAND ${CMAKE_COMMAND} -DSAFIRE=$<TARGET_FILE:safire> ${_args} -DBRIDGE=${bridge}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_test_${bridge} -P
                     ${CMAKE_CURRENT_LIST_DIR}/run_test.cmake)
    set_tests_properties(safire_run_leaves_its_outputs_${bridge} PROPERTIES LABELS "cli")
endforeach()

# No name from a scene reaches a shell or gnuplot as text, and a scene writes only below the
# working directory unless the command line says otherwise.
add_test(NAME safire_hostile_names_run_no_command
         COMMAND ${CMAKE_COMMAND} -DSAFIRE=$<TARGET_FILE:safire> -DSCENE=${_scenes}/short_wet.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/hostile_names_test -P
                 ${CMAKE_CURRENT_LIST_DIR}/hostile_names_test.cmake)
set_tests_properties(safire_hostile_names_run_no_command PROPERTIES LABELS "cli")

# Killed at random moments, many times over, a run restarts from its last complete checkpoint
# and ends with the bytes of a run never stopped.
add_test(NAME safire_run_killed_and_restarted_ends_bit_for_bit
         COMMAND ${CMAKE_COMMAND} -DSAFIRE=$<TARGET_FILE:safire> -DSCENE=${_scenes}/short_wet.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/kill_restart_test -P
                 ${CMAKE_CURRENT_LIST_DIR}/kill_restart_test.cmake)
set_tests_properties(safire_run_killed_and_restarted_ends_bit_for_bit PROPERTIES LABELS "cli")

# A bed that blows up stops with the step, the particles and the reason.
add_test(NAME safire_blown_up_bed_stops_with_the_reason
         COMMAND ${CMAKE_COMMAND} -DSAFIRE=$<TARGET_FILE:safire> -DSCENE=${_scenes}/short_wet.toml
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/blow_up_test -P
                 ${CMAKE_CURRENT_LIST_DIR}/blow_up_test.cmake)
set_tests_properties(safire_blown_up_bed_stops_with_the_reason PROPERTIES LABELS "cli")
