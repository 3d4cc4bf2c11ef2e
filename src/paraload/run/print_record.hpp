// One printed block of the ZK886 listing: the 84 quantities of the manual's
// section IV-2, in the listing's order and units (degrees, N, m, s).
//
// These are the names users compare with archived listings, so the column
// names are the FORTRAN ones (see docs/names.md); the fields are readable.
#pragma once

#include <array>
#include <string_view>

// The initial-geometry block the listing prints before the first one.
#include "paraload/dynamics/initial_geometry_report.hpp"

namespace paraload {

struct PrintRecord {
    // row 1
    double time;                     // T
    double range;                    // X
    double horizontal_velocity;      // XD
    double horizontal_accel;         // XDD
    double total_accel;              // VD
    double flight_path_deg;          // GAMDEG
    double mach;                     // AM
    double riser_tension;            // TENS
    double pull_off_angle_deg;       // PHIDEG
    double force_x;                  // QX
    double axial_coefficient;        // CA
    double decel_axial_coefficient;  // CAP
    // row 2
    double rcs_torque;                // TORQ
    double altitude;                  // Z
    double vertical_velocity;         // ZD
    double vertical_accel;            // ZDD
    double decel_total_accel;         // VPD
    double decel_flight_path_deg;     // GAMPDE
    double decel_mach;                // AMP
    double riser_damping_force;       // DAMP
    double pull_off_rate_deg;         // PHIDDE
    double force_z;                   // QZ
    double normal_coefficient;        // CN
    double decel_normal_coefficient;  // CNP
    // row 3
    double mass;                      // M
    double pitch_deg;                 // THEDEG
    double pitch_rate_deg;            // THEDDE
    double pitch_accel_deg;           // THEDDD
    double axial_load_g;              // NA
    double angle_of_attack_deg;       // ALPDEG
    double dynamic_pressure;          // DYPR
    double riser_unstretched_length;  // LT0
    double riser_angle_deg;           // MUDEG
    double moment_theta;              // QTHE
    double moment_coefficient;        // CM
    double decel_moment_coefficient;  // CMP
    // row 4
    double decel_mass;                 // MP (with added mass)
    double decel_range;                // XP
    double decel_horizontal_velocity;  // XPD
    double decel_horizontal_accel;     // XPDD
    double normal_load_g;              // NN
    double decel_angle_of_attack_deg;  // ALPPDE
    double decel_dynamic_pressure;     // DYPRP
    double riser_length;               // LT
    double riser_angle_rate_deg;       // MUDDEG
    double decel_force_x;              // QXP
    double damping_coefficient;        // CMQ
    double decel_damping_coefficient;  // CMQP
    // row 5
    double pitch_inertia;            // IY
    double decel_altitude;           // ZP
    double decel_vertical_velocity;  // ZPD
    double decel_vertical_accel;     // ZPDD
    double decel_axial_load_g;       // NAP
    double speed;                    // V
    double decel_reference_length;   // DP
    double riser_length_rate;        // LTD
    double riser_direction_deg;      // CHIDEG
    double decel_force_z;            // QZP
    double system_stiffness;         // K
    double decel_drag_area;          // CAAP
    // row 6
    double decel_pitch_inertia;       // IYP
    double decel_pitch_deg;           // THPDEG
    double decel_pitch_rate_deg;      // THPDDE
    double decel_pitch_accel_deg;     // THPDDD
    double decel_normal_load_g;       // NNP
    double decel_speed;               // VP
    double density;                   // RHO
    double body_separation;           // DCG
    double riser_direction_rate_deg;  // CHIDDE
    double decel_moment_theta;        // QTHEP
    double riser_damping;             // C
    double decel_reference_area;      // SPI
    // row 7
    double confluence_angle_deg;        // LAMDEG
    double riser_dx;                    // A
    double riser_dz;                    // B
    double sector_limit1_deg;           // PHI1DE
    double sector_limit2_deg;           // PHI2DE
    double confluence_axial;            // ABAR
    double confluence_lateral;          // BBAR
    double decel_confluence_angle_deg;  // NUPDEG
    double decel_confluence_axial;      // APBAR
    double decel_confluence_lateral;    // BPBAR
    double decel_confluence_distance;   // LOP
    double gust_velocity;               // VG
};

struct PrintColumn {
    std::string_view name;  // FORTRAN name, as in the CSV header
    std::string_view unit;
    double PrintRecord::*field;
};

inline constexpr int kPrintColumns = 84;

// The listing's order: 7 rows of 12.
inline constexpr std::array<PrintColumn, kPrintColumns> kPrintColumnTable{{
    {"T", "s", &PrintRecord::time},
    {"X", "m", &PrintRecord::range},
    {"XD", "m/s", &PrintRecord::horizontal_velocity},
    {"XDD", "m/s2", &PrintRecord::horizontal_accel},
    {"VD", "m/s2", &PrintRecord::total_accel},
    {"GAMDEG", "deg", &PrintRecord::flight_path_deg},
    {"AM", "", &PrintRecord::mach},
    {"TENS", "N", &PrintRecord::riser_tension},
    {"PHIDEG", "deg", &PrintRecord::pull_off_angle_deg},
    {"QX", "N", &PrintRecord::force_x},
    {"CA", "", &PrintRecord::axial_coefficient},
    {"CAP", "", &PrintRecord::decel_axial_coefficient},
    {"TORQ", "N m", &PrintRecord::rcs_torque},
    {"Z", "m", &PrintRecord::altitude},
    {"ZD", "m/s", &PrintRecord::vertical_velocity},
    {"ZDD", "m/s2", &PrintRecord::vertical_accel},
    {"VPD", "m/s2", &PrintRecord::decel_total_accel},
    {"GAMPDE", "deg", &PrintRecord::decel_flight_path_deg},
    {"AMP", "", &PrintRecord::decel_mach},
    {"DAMP", "N", &PrintRecord::riser_damping_force},
    {"PHIDDE", "deg/s", &PrintRecord::pull_off_rate_deg},
    {"QZ", "N", &PrintRecord::force_z},
    {"CN", "", &PrintRecord::normal_coefficient},
    {"CNP", "", &PrintRecord::decel_normal_coefficient},
    {"M", "kg", &PrintRecord::mass},
    {"THEDEG", "deg", &PrintRecord::pitch_deg},
    {"THEDDE", "deg/s", &PrintRecord::pitch_rate_deg},
    {"THEDDD", "deg/s2", &PrintRecord::pitch_accel_deg},
    {"NA", "g", &PrintRecord::axial_load_g},
    {"ALPDEG", "deg", &PrintRecord::angle_of_attack_deg},
    {"DYPR", "N/m2", &PrintRecord::dynamic_pressure},
    {"LT0", "m", &PrintRecord::riser_unstretched_length},
    {"MUDEG", "deg", &PrintRecord::riser_angle_deg},
    {"QTHE", "N m", &PrintRecord::moment_theta},
    {"CM", "", &PrintRecord::moment_coefficient},
    {"CMP", "", &PrintRecord::decel_moment_coefficient},
    {"MP", "kg", &PrintRecord::decel_mass},
    {"XP", "m", &PrintRecord::decel_range},
    {"XPD", "m/s", &PrintRecord::decel_horizontal_velocity},
    {"XPDD", "m/s2", &PrintRecord::decel_horizontal_accel},
    {"NN", "g", &PrintRecord::normal_load_g},
    {"ALPPDE", "deg", &PrintRecord::decel_angle_of_attack_deg},
    {"DYPRP", "N/m2", &PrintRecord::decel_dynamic_pressure},
    {"LT", "m", &PrintRecord::riser_length},
    {"MUDDEG", "deg/s", &PrintRecord::riser_angle_rate_deg},
    {"QXP", "N", &PrintRecord::decel_force_x},
    {"CMQ", "1/rad", &PrintRecord::damping_coefficient},
    {"CMQP", "1/rad", &PrintRecord::decel_damping_coefficient},
    {"IY", "kg m2", &PrintRecord::pitch_inertia},
    {"ZP", "m", &PrintRecord::decel_altitude},
    {"ZPD", "m/s", &PrintRecord::decel_vertical_velocity},
    {"ZPDD", "m/s2", &PrintRecord::decel_vertical_accel},
    {"NAP", "g", &PrintRecord::decel_axial_load_g},
    {"V", "m/s", &PrintRecord::speed},
    {"DP", "m", &PrintRecord::decel_reference_length},
    {"LTD", "m/s", &PrintRecord::riser_length_rate},
    {"CHIDEG", "deg", &PrintRecord::riser_direction_deg},
    {"QZP", "N", &PrintRecord::decel_force_z},
    {"K", "N/m", &PrintRecord::system_stiffness},
    {"CAAP", "m2", &PrintRecord::decel_drag_area},
    {"IYP", "kg m2", &PrintRecord::decel_pitch_inertia},
    {"THPDEG", "deg", &PrintRecord::decel_pitch_deg},
    {"THPDDE", "deg/s", &PrintRecord::decel_pitch_rate_deg},
    {"THPDDD", "deg/s2", &PrintRecord::decel_pitch_accel_deg},
    {"NNP", "g", &PrintRecord::decel_normal_load_g},
    {"VP", "m/s", &PrintRecord::decel_speed},
    {"RHO", "kg/m3", &PrintRecord::density},
    {"DCG", "m", &PrintRecord::body_separation},
    {"CHIDDE", "deg/s", &PrintRecord::riser_direction_rate_deg},
    {"QTHEP", "N m", &PrintRecord::decel_moment_theta},
    {"C", "N s/m", &PrintRecord::riser_damping},
    {"SPI", "m2", &PrintRecord::decel_reference_area},
    {"LAMDEG", "deg", &PrintRecord::confluence_angle_deg},
    {"A", "m", &PrintRecord::riser_dx},
    {"B", "m", &PrintRecord::riser_dz},
    {"PHI1DE", "deg", &PrintRecord::sector_limit1_deg},
    {"PHI2DE", "deg", &PrintRecord::sector_limit2_deg},
    {"ABAR", "m", &PrintRecord::confluence_axial},
    {"BBAR", "m", &PrintRecord::confluence_lateral},
    {"NUPDEG", "deg", &PrintRecord::decel_confluence_angle_deg},
    {"APBAR", "m", &PrintRecord::decel_confluence_axial},
    {"BPBAR", "m", &PrintRecord::decel_confluence_lateral},
    {"LOP", "m", &PrintRecord::decel_confluence_distance},
    {"VG", "m/s", &PrintRecord::gust_velocity},
}};

}  // namespace paraload
