// The initial-geometry block printed before each run (BRIDLE's and SUSPEN's
// initial computations): what the model computes once from the case, so it
// lives with the model, below the run and the listing that print it.
#pragma once

#include <array>
#include <string_view>

namespace paraload {

// In the listing's order, lengths in m, angles in deg.
struct InitialGeometryReport {
    double LH1, LH2, A1BAR, A2BAR, B1BAR, B2BAR, L1, L2, DL, L0, BET1, BET2;
    double EPS1, EPS2, ETA1, ETA2, SIG1, SIG2, LAM1, LAM2, LAM0, NU, A0BAR, B0BAR;
    double KSPKB, KSPKH1, KSPKH2, T_INF, DT_INF, THEDU, THEDL, TORQUE, DT_VALVE, LS1, LS2, DLP;
    double LOP, LAMOP, NUP, APBAR, BPBAR, EPS1P, EPS2P, DT, KH1, KH2;
};

struct GeometryColumn {
    std::string_view name;  // as in the listing's heading
    std::string_view unit;
    double InitialGeometryReport::*field;
};

inline constexpr std::array<GeometryColumn, 46> kGeometryColumnTable{{
    {"LH1", "m", &InitialGeometryReport::LH1},
    {"LH2", "m", &InitialGeometryReport::LH2},
    {"A1BAR", "m", &InitialGeometryReport::A1BAR},
    {"A2BAR", "m", &InitialGeometryReport::A2BAR},
    {"B1BAR", "m", &InitialGeometryReport::B1BAR},
    {"B2BAR", "m", &InitialGeometryReport::B2BAR},
    {"L1", "m", &InitialGeometryReport::L1},
    {"L2", "m", &InitialGeometryReport::L2},
    {"DL", "m", &InitialGeometryReport::DL},
    {"LO", "m", &InitialGeometryReport::L0},
    {"BET1", "deg", &InitialGeometryReport::BET1},
    {"BET2", "deg", &InitialGeometryReport::BET2},
    {"EPS1", "deg", &InitialGeometryReport::EPS1},
    {"EPS2", "deg", &InitialGeometryReport::EPS2},
    {"ETA1", "deg", &InitialGeometryReport::ETA1},
    {"ETA2", "deg", &InitialGeometryReport::ETA2},
    {"SIG1", "deg", &InitialGeometryReport::SIG1},
    {"SIG2", "deg", &InitialGeometryReport::SIG2},
    {"LAM1", "deg", &InitialGeometryReport::LAM1},
    {"LAM2", "deg", &InitialGeometryReport::LAM2},
    {"LAM0", "deg", &InitialGeometryReport::LAM0},
    {"NU", "deg", &InitialGeometryReport::NU},
    {"A0BAR", "m", &InitialGeometryReport::A0BAR},
    {"B0BAR", "m", &InitialGeometryReport::B0BAR},
    {"KSPKB", "N/m", &InitialGeometryReport::KSPKB},
    {"KSPKH1", "N/m", &InitialGeometryReport::KSPKH1},
    {"KSPKH2", "N/m", &InitialGeometryReport::KSPKH2},
    {"T-INF", "s", &InitialGeometryReport::T_INF},
    {"DT-INF", "s", &InitialGeometryReport::DT_INF},
    {"THEDU", "deg/s", &InitialGeometryReport::THEDU},
    {"THEDL", "deg/s", &InitialGeometryReport::THEDL},
    {"TORQUE", "N m", &InitialGeometryReport::TORQUE},
    {"DT-VALVE", "s", &InitialGeometryReport::DT_VALVE},
    {"LS1", "m", &InitialGeometryReport::LS1},
    {"LS2", "m", &InitialGeometryReport::LS2},
    {"DLP", "m", &InitialGeometryReport::DLP},
    {"LOP", "m", &InitialGeometryReport::LOP},
    {"LAMOP", "deg", &InitialGeometryReport::LAMOP},
    {"NUP", "deg", &InitialGeometryReport::NUP},
    {"APBAR", "m", &InitialGeometryReport::APBAR},
    {"BPBAR", "m", &InitialGeometryReport::BPBAR},
    {"EPS1P", "deg", &InitialGeometryReport::EPS1P},
    {"EPS2P", "deg", &InitialGeometryReport::EPS2P},
    {"DT", "s", &InitialGeometryReport::DT},
    {"KH1", "N/m", &InitialGeometryReport::KH1},
    {"KH2", "N/m", &InitialGeometryReport::KH2},
}};

}  // namespace paraload
