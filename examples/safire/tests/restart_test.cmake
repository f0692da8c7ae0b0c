# `safire dem --restart`, `safire run --restart` or `safire umf --restart` (SUBCOMMAND) end to end:
# settle a scene, run it uninterrupted with a checkpoint every T = 0.02 s to a little past 2T
# (umf: to the end of the scene's experiment); run it again to a little past T (umf: stopped
# there by --duration), and restart that run's checkpoint (written at T) up to the first run's
# end. The restarted run's last checkpoint must equal the uninterrupted run's byte for byte, and
# so must its series.csv; for `run` also its gas checkpoint, pressure_drop.csv, last gas map and
# time averages (averages.csv, averages.vtk: the GAS table of `run` must ask for them);
# for `umf` its gas checkpoint, umf.csv and the u_mf it prints.
#   cmake -DSAFIRE=<safire> -DSCENE=<scene.toml> -DSUBCOMMAND=dem|run|umf [-DGAS=<[gas] table>]
#         -DWORK=<scratch directory> -P restart_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SCENE} text)
string(REGEX REPLACE "\n\\[run\\][^[]*" "\n" text "${text}")
string(REGEX REPLACE "\n\\[output\\][^[]*" "\n" text "${text}")
set(compared checkpoint.state series.csv)
set(stop_half "")
if(SUBCOMMAND STREQUAL "run")
    list(APPEND compared gas_checkpoint.state pressure_drop.csv gas_0004.vtk averages.csv
         averages.vtk)
elseif(SUBCOMMAND STREQUAL "umf")
    set(compared umf_checkpoint.state umf_gas_checkpoint.state umf.csv)
    set(stop_half --duration 0.021)
endif()
# A series row every 0.0007 s: the half run writes one at 0.0203 s, past its checkpoint.
foreach(part half full)
    if(part STREQUAL "half")
        set(duration 0.021)
    else()
        set(duration 0.041)
    endif()
    file(WRITE ${WORK}/${part}.toml "${text}\n[run]\nduration = ${duration}\n"
               "[output]\ndirectory = \"out\"\ncheckpoint_every = 0.02\n"
               "csv_every = 0.0007\nvtk_every = 0.01\n${GAS}")
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/run_safire.cmake)

safire(settle ${WORK}/full.toml)
safire(${SUBCOMMAND} ${WORK}/full.toml --json)
string(REGEX MATCH "\"umf\": [^,]+" umf_uninterrupted "${safire_output}")
file(MAKE_DIRECTORY ${WORK}/uninterrupted)
foreach(file IN LISTS compared)
    file(RENAME ${WORK}/out/${file} ${WORK}/uninterrupted/${file})
endforeach()
safire(${SUBCOMMAND} ${WORK}/half.toml ${stop_half})
file(REMOVE ${WORK}/out/settled.bed) # the restart must start from the checkpoint, not the bed
safire(${SUBCOMMAND} ${WORK}/full.toml --restart --json)
string(REGEX MATCH "\"umf\": [^,]+" umf_restarted "${safire_output}")
if(SUBCOMMAND STREQUAL "umf" AND (NOT umf_uninterrupted OR
                                  NOT umf_restarted STREQUAL umf_uninterrupted))
    message(FATAL_ERROR "u_mf: '${umf_uninterrupted}' uninterrupted, '${umf_restarted}' restarted")
endif()
foreach(file IN LISTS compared)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/out/${file}
                            ${WORK}/uninterrupted/${file} RESULT_VARIABLE differ)
    if(differ)
        message(FATAL_ERROR "the restarted run's ${file} differs from the uninterrupted run's")
    endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
