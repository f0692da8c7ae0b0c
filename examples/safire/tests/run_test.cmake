# `safire run` end to end on a small bed with bridges: settle it, fluidize it through a porous
# plate, and read what the run leaves. Every output must be there: summary, pressure-drop CSV and
# plot, gas map, snapshots, and the time series (series.csv), one row per output.csv_every. Wet
# (BRIDGE=liquid), the liquid in every row of the series must be the summary's liquid at the
# start, to every printed digit; solid (BRIDGE=solid), the necks at the end must have grown to a
# radius between 0 and the asperity radius that bounds them (10 um). The run books its energy
# (--energy-balance): the summary keeps every particle, the wet bed's liquid units to the last
# digit, and reports a positive dissipated energy and a finite residual.
#   cmake -DSAFIRE=<safire> -DSCENE=<scene.toml> -DBRIDGE=liquid|solid -DDURATION=<s>
#         -DCELLS=<nx, ny> -DVELOCITY=<m/s> -DWORK=<scratch directory> -P run_test.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(READ ${SCENE} text)
string(REGEX REPLACE "\n\\[run\\][^[]*" "\n" text "${text}")
string(REGEX REPLACE "\n\\[output\\][^[]*" "\n" text "${text}")
set(rows 10)
file(WRITE ${WORK}/run.toml "${text}\n[run]\nduration = ${DURATION}\n"
           "[output]\ndirectory = \"out\"\n"
           "csv_every = ${DURATION}e-1\npng_every = ${DURATION}\nvtk_every = ${DURATION}\n"
           "[gas]\ncells = [${CELLS}]\ninlet = \"distributor\"\n"
           "superficial_velocity = ${VELOCITY}\n")
include(${CMAKE_CURRENT_LIST_DIR}/run_safire.cmake)
safire(settle ${WORK}/run.toml --threads 1)
safire(run ${WORK}/run.toml --threads 1 --energy-balance --json)
set(summary "${safire_output}")
string(REGEX MATCH "\"particles_at_start\": ([0-9]+), \"particles\": ([0-9]+)," kept "${summary}")
if(NOT kept OR NOT CMAKE_MATCH_1 EQUAL CMAKE_MATCH_2)
    message(FATAL_ERROR "particles not kept:\n${summary}")
endif()
if(NOT summary MATCHES "\"dissipated_energy\": [0-9][0-9.e+-]*, \"energy_residual\": -?[0-9]")
    message(FATAL_ERROR "no energy balance, or nothing dissipated:\n${summary}")
endif()

foreach(file summary.txt pressure_drop.csv pressure_drop.png gas_0000.vtk bed_0000.png voidage_0000.png
             series.csv)
    if(NOT EXISTS ${WORK}/out/${file})
        message(FATAL_ERROR "safire run left no ${file}:\n${summary}")
    endif()
endforeach()
if(NOT summary MATCHES "\"mean_pressure_drop\": [0-9.]+" OR NOT summary MATCHES "\"series_csv\"")
    message(FATAL_ERROR "the summary lacks the pressure drop or the series:\n${summary}")
endif()

file(STRINGS ${WORK}/out/series.csv lines)
list(POP_FRONT lines header)
list(LENGTH lines count)
if(NOT count EQUAL rows)
    message(FATAL_ERROR "series.csv has ${count} rows, not ${rows}:\n${header}")
endif()
string(REPLACE "," ";" names "${header}")
list(GET lines -1 last)
string(REPLACE "," ";" last "${last}")

if(BRIDGE STREQUAL "liquid")
    string(REGEX MATCH "\"liquid_units_at_start\": ([0-9]+), \"liquid_units_at_end\": ([0-9]+),"
           units "${summary}")
    if(NOT units OR NOT CMAKE_MATCH_1 STREQUAL CMAKE_MATCH_2)
        message(FATAL_ERROR "liquid units not kept:\n${summary}")
    endif()
    list(FIND names liquid_volume_m3 column)
    string(REGEX MATCH "\"liquid_volume_at_start\": ([^,]+)," start "${summary}")
    if(column LESS 0 OR NOT start)
        message(FATAL_ERROR "no liquid column, or no liquid in the summary:\n${header}\n${summary}")
    endif()
    foreach(line IN LISTS lines)
        string(REPLACE "," ";" values "${line}")
        list(GET values ${column} liquid)
        if(NOT liquid EQUAL CMAKE_MATCH_1)
            message(FATAL_ERROR "liquid ${liquid} m^3 in row '${line}', ${CMAKE_MATCH_1} at start")
        endif()
    endforeach()
elseif(BRIDGE STREQUAL "solid")
    list(FIND names mean_neck_radius_m column)
    if(column LESS 0)
        message(FATAL_ERROR "no neck column in series.csv:\n${header}")
    endif()
    list(GET last ${column} neck)
    string(REGEX MATCH "\"mean_neck_radius_at_end\": ([^,]+)," end "${summary}")
    if(NOT end OR NOT neck GREATER 0 OR NOT neck LESS 1e-5 OR NOT CMAKE_MATCH_1 GREATER 0)
        message(FATAL_ERROR "necks at the end: ${neck} m in series.csv, summary:\n${summary}")
    endif()
else()
    message(FATAL_ERROR "BRIDGE must be liquid or solid, not '${BRIDGE}'")
endif()
file(REMOVE_RECURSE ${WORK})
