#include "simulate/setting_bounds.h"

#include <stdexcept>

namespace stride {

const std::vector<SettingBound>& settingBounds() {
    static const std::vector<SettingBound> table = {
        // --- the model file's `simulation:` block (and the options that override it)
        {"accuracy", "", {1e-14, 0.5, false, false,
                          "Simbody's integrators assert accuracy < 1, and an error estimate above 0.5 "
                          "controls nothing; below 1e-14 double precision cannot meet it"}},
        {"max_step", "s", {1e-6, 0.1, false, false,
                           "a step of a stride (about 0.35 s) must be resolved by several steps, and "
                           "below 1e-6 s no max_steps within its bound could finish it"}},
        {"max_step_flight", "s", {1e-6, 0.1, false, false, "as max_step"}},
        {"smooth_jacobian_steps", "", {1, 1000, false, false,
                                       "1 rebuilds every step; a Jacobian older than 1000 steps is "
                                       "no longer the system's"}},
        {"max_steps", "", {1, 1e8, false, false,
                           "integrator steps per simulation; 1e8 steps take hours at any accuracy"}},
        {"fixed_steps", "", {0, 1e6, false, false,
                             "equal integrator steps over the step, without error control (0: adaptive); "
                             "1e6 steps take hours"}},
        {"max_cpu_seconds", "s", {0, 86400, true, false, "CPU time per simulation: positive, at most a day"}},
        {"fall.min_hip_height", "m", {0, 3, false, false, "a height above the ground of a human hip"}},
        {"fall.max_trunk_tilt_deg", "deg", {0, 180, true, false, "a tilt of the trunk from upright"}},
        {"contact_threshold_bw", "BW", {0, 1, true, false,
                                        "a vertical force that counts as contact: positive, at most "
                                        "body weight"}},
        {"sample_interval", "s", {1e-5, 0.01, false, false,
                                  "below 1e-5 s a stride's samples grow to hundreds of megabytes; above "
                                  "0.01 s a 0.1 s stance phase has too few samples for its measures"}},
        // --- a solution
        {"stride_duration", "s", {0.1, 5, false, false,
                                  "a human stride lasts 0.5-1.5 s; the samples of one run stay bounded"}},
        {"mtp_stiffness", "N m/rad", {0, 1e5, false, false, "a toe joint's rotational stiffness"}},
        {"arm_swing.amplitude_bw", "BW", {0, 1, false, false, "an arm-swing force up to body weight"}},
        {"arm_swing.phase", "rad", {-100, 100, false, false, "a phase angle"}},
        {"initial.angles_deg", "deg", {-360, 360, false, false, "an angle within one turn"}},
        {"initial.speeds_deg_per_s", "deg/s", {-36000, 36000, false, false,
                                               "an angular speed below 100 turns per second"}},
        {"trunk_velocity.x", "m/s", {-20, 20, false, false, "the fastest human sprint is about 12 m/s"}},
        {"trunk_velocity.y", "m/s", {-10, 10, false, false,
                                     "a vertical speed at heel-strike of a few m/s; 10 m/s is a 5 m fall"}},
        // --- command-line options of the analyses
        {"fd_step", "", {0, 0.1, true, false,
                         "a finite-difference step in units of each variable's scale: positive, at most "
                         "a tenth of it"}},
        {"rank_timeout", "s", {0, 1e6, false, false, "seconds a rank may hold a candidate (0: automatic)"}},
        {"seconds", "s", {1e-3, 1e9, false, false, "a wall-time budget: positive, at most 30 years"}},
    };
    return table;
}

const Bound& settingBound(const std::string& key) {
    for (const auto& s : settingBounds())
        if (key == s.key) return s.bound;
    throw std::logic_error("no setting bound for '" + key + "'");
}

}  // namespace stride
