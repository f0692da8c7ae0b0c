# cohesive-calc bridge: JSON keys, the thesis' regression as printed (Eq. 2.8 evaluated by hand),
# the work to rupture (the library's test checks its values),
# the exact solver's limit, rupture, the curve, and one-line errors with status 2.
set(_calc $<TARGET_FILE:cohesive-calc>)
# Eq. 2.9 at V^ = 1e-3, theta = 0, h^ = 0: exp(0.61125) + 0.04899 = 1.89172 (by hand).
cohesive_add_cli_test(NAME calc_bridge_mikami_json
    MATCH "\\{\"force_hat\": 1\\.8917159[0-9]*, \"rupture_gap_hat\": [0-9.e-]+, \"rupture_work_hat\": 0\\.04[0-9]*, \"filling_angle\": null, \"ruptured\": false\\}"
    COMMAND ${_calc} bridge --model mikami --volume-hat 1e-3 --angle 0 --gap-hat 0 --json)
# Willett's full form at contact, V^ = 1e-3, theta = 0: 2 exp(f1), f1 = -0.44507 - 0.1119 x
# - 0.012101 x^2 - 0.0005 x^3 with x = ln 1e-3: 1.8375617 (by hand).
cohesive_add_cli_test(NAME calc_bridge_willett_full_contact
    MATCH "\\{\"force_hat\": 1\\.8375617[0-9]*, \"rupture_gap_hat\": 0\\.101[0-9]*,"
    COMMAND ${_calc} bridge --model willett-full --volume-hat 1e-3 --angle 0 --gap-hat 0 --json)
# Exact, V^ -> 0 at contact: F^ -> 4 cos(theta) for a wall (3.98 at V^ = 1e-7, theta = 0).
cohesive_add_cli_test(NAME calc_bridge_exact_wall
    MATCH "\"force_hat\": 3\\.98[0-9]*, .*\"filling_angle\": 0\\.01[0-9]*, \"ruptured\": false"
    COMMAND ${_calc} bridge --model exact --geometry sphere-wall --volume-hat 1e-7 --gap-hat 0 --json)
cohesive_add_cli_test(NAME calc_bridge_ruptured
    MATCH "\"force_hat\": 0, \"rupture_gap_hat\": 0\\.10[0-9]*, \"rupture_work_hat\": 0\\.04[0-9]*, \"filling_angle\": null, \"ruptured\": true"
    COMMAND ${_calc} bridge --model table --volume-hat 1e-3 --gap-hat 0.2 --json)
cohesive_add_cli_test(NAME calc_bridge_curve MATCH "gap_hat,force_hat.0,1\\.87938[0-9]*.*,0.$"
    COMMAND ${_calc} bridge --model willett --volume-hat 1e-3 --angle 20 --curve 5)
cohesive_add_cli_test(NAME calc_bridge_out_of_range EXIT 2 MATCH "volume_hat = 0\\.05[0-9]* is invalid \\(valid: \\[1e-05, 0\\.01\\] for mikami"
    COMMAND ${_calc} bridge --model mikami --volume-hat 0.05 --gap-hat 0)
cohesive_add_cli_test(NAME calc_bridge_negative_volume EXIT 2 MATCH "volume_hat = -0.001 is invalid"
    COMMAND ${_calc} bridge --volume-hat -1e-3 --gap-hat 0)
cohesive_add_cli_test(NAME calc_bridge_nan_gap EXIT 2 MATCH "not a finite number"
    COMMAND ${_calc} bridge --volume-hat 1e-3 --gap-hat nan)
cohesive_add_cli_test(NAME calc_bridge_bad_model EXIT 2 MATCH "is not one of"
    COMMAND ${_calc} bridge --model magic --volume-hat 1e-3 --gap-hat 0)
