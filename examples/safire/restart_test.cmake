# `safire dem --restart` or `safire run --restart` (SUBCOMMAND) end to end: settle a scene, run it
# uninterrupted with a checkpoint every T = 0.02 s to a little past 2T; run it again to a little
# past T, and restart that run's checkpoint (written at T) up to the first run's end. The
# restarted run's last checkpoint (at 2T) must equal the uninterrupted run's byte for byte, and
# so must its series.csv; for `run` also its gas checkpoint, pressure_drop.csv and last gas map.
#   cmake -DSAFIRE=<safire> -DSCENE=<scene.toml> -DSUBCOMMAND=dem|run [-DGAS=<[gas] table>]
#         -DWORK=<scratch directory> -P restart_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SCENE} text)
string(REGEX REPLACE "\n\\[run\\][^[]*" "\n" text "${text}")
string(REGEX REPLACE "\n\\[output\\][^[]*" "\n" text "${text}")
set(compared checkpoint.state series.csv)
if(SUBCOMMAND STREQUAL "run")
    list(APPEND compared gas_checkpoint.state pressure_drop.csv gas_0004.vtk)
endif()
# A series row every 0.0007 s: the half run writes one at 0.0203 s, past its checkpoint.
foreach(part half full)
    if(part STREQUAL "half")
        set(duration 0.021)
    else()
        set(duration 0.041)
    endif()
    file(WRITE ${WORK}/${part}.toml "${text}\n[run]\nduration = ${duration}\n"
               "[output]\ndirectory = \"${WORK}/out\"\ncheckpoint_every = 0.02\n"
               "csv_every = 0.0007\nvtk_every = 0.01\n${GAS}")
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/run_safire.cmake)

safire(settle ${WORK}/full.toml)
safire(${SUBCOMMAND} ${WORK}/full.toml)
file(MAKE_DIRECTORY ${WORK}/uninterrupted)
foreach(file IN LISTS compared)
    file(RENAME ${WORK}/out/${file} ${WORK}/uninterrupted/${file})
endforeach()
safire(${SUBCOMMAND} ${WORK}/half.toml)
file(REMOVE ${WORK}/out/settled.bed) # the restart must start from the checkpoint, not the bed
safire(${SUBCOMMAND} ${WORK}/full.toml --restart)
foreach(file IN LISTS compared)
    execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/out/${file}
                            ${WORK}/uninterrupted/${file} RESULT_VARIABLE differ)
    if(differ)
        message(FATAL_ERROR "the restarted run's ${file} differs from the uninterrupted run's")
    endif()
endforeach()
file(REMOVE_RECURSE ${WORK})
