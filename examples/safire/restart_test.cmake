# `safire dem --restart` end to end: settle a scene, run it uninterrupted with a checkpoint every
# T = 0.02 s to a little past 2T; run it again to a little past T, and restart that run's
# checkpoint (written at T) up to the first run's end. The restarted run's last checkpoint (at
# 2T) must equal the uninterrupted run's byte for byte.
#   cmake -DSAFIRE=<safire> -DSCENE=<scene.toml> -DWORK=<scratch directory> -P restart_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SCENE} text)
string(REGEX REPLACE "\n\\[run\\][^[]*" "\n" text "${text}")
string(REGEX REPLACE "\n\\[output\\][^[]*" "\n" text "${text}")
foreach(part half full)
    if(part STREQUAL "half")
        set(duration 0.021)
    else()
        set(duration 0.041)
    endif()
    file(WRITE ${WORK}/${part}.toml "${text}\n[run]\nduration = ${duration}\n"
               "[output]\ndirectory = \"${WORK}/out\"\ncheckpoint_every = 0.02\n")
endforeach()

include(${CMAKE_CURRENT_LIST_DIR}/run_safire.cmake)

safire(settle ${WORK}/full.toml)
safire(dem ${WORK}/full.toml)
file(RENAME ${WORK}/out/checkpoint.state ${WORK}/uninterrupted.state)
safire(dem ${WORK}/half.toml)
file(REMOVE ${WORK}/out/settled.bed) # the restart must start from the checkpoint, not the bed
safire(dem ${WORK}/full.toml --restart)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/out/checkpoint.state
                        ${WORK}/uninterrupted.state RESULT_VARIABLE differ)
if(differ)
    message(FATAL_ERROR "the restarted run's final state differs from the uninterrupted run's")
endif()
file(REMOVE_RECURSE ${WORK})
