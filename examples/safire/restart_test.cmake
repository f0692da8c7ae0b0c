# `safire dem --restart` end to end: settle a scene, run it uninterrupted with a checkpoint every
# T = 0.02 s to a little past 2T; run it again to a little past T, and restart that run's
# checkpoint (written at T) up to the first run's end. The restarted run's last checkpoint (at
# 2T) must equal the uninterrupted run's byte for byte, and so must its series.csv.
#   cmake -DSAFIRE=<safire> -DSCENE=<scene.toml> -DWORK=<scratch directory> -P restart_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SCENE} text)
string(REGEX REPLACE "\n\\[run\\][^[]*" "\n" text "${text}")
string(REGEX REPLACE "\n\\[output\\][^[]*" "\n" text "${text}")
# A series row every 0.0007 s: the half run writes one at 0.0203 s, past its checkpoint.
foreach(part half full)
    if(part STREQUAL "half")
        set(duration 0.021)
    else()
        set(duration 0.041)
    endif()
    file(WRITE ${WORK}/${part}.toml "${text}\n[run]\nduration = ${duration}\n"
               "[output]\ndirectory = \"${WORK}/out\"\ncheckpoint_every = 0.02\n"
               "csv_every = 0.0007\n")
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/run_safire.cmake)

safire(settle ${WORK}/full.toml)
safire(dem ${WORK}/full.toml)
file(RENAME ${WORK}/out/checkpoint.state ${WORK}/uninterrupted.state)
file(RENAME ${WORK}/out/series.csv ${WORK}/uninterrupted.csv)
safire(dem ${WORK}/half.toml)
file(REMOVE ${WORK}/out/settled.bed) # the restart must start from the checkpoint, not the bed
safire(dem ${WORK}/full.toml --restart)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/out/checkpoint.state
                        ${WORK}/uninterrupted.state RESULT_VARIABLE differ)
if(differ)
    message(FATAL_ERROR "the restarted run's final state differs from the uninterrupted run's")
endif()
# The series too: the half run's rows past its checkpoint give way to the restarted run's.
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/out/series.csv
                        ${WORK}/uninterrupted.csv RESULT_VARIABLE differ)
if(differ)
    message(FATAL_ERROR "the restarted run's series.csv differs from the uninterrupted run's")
endif()
file(REMOVE_RECURSE ${WORK})
