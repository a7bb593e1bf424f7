#pragma once
// SLAMMER's own numbers for the three records of data/records: its rigorous rigid-block, decoupled
// and coupled analyses, its "normal" and "inverse" polarity columns, permanent displacement.
//
// Provenance: SLAMMER's Java source (Jibson, Rathje, Jibson and Lee, USGS; public domain), the
// project's repository as published on GitHub (maddyblue/slammer): RigidBlock.SlammerRigorous and
// Coupled.Coupled at commit 1c2ca7c, Decoupled.Decoupled at ce6dc16 (its foundation damping capped
// at 0.2 as in SLAMMER 1.1; with Vr = Vs both versions add 0.2). Their analysis classes were run
// headless with openjdk 17 (graphing stubbed out, as SlammerTest does with Analysis.testing), on
// 2026-12-17, as its ResultsPanel calls them: "normal" passes the record times +1 and "inverse"
// times -1 to every analysis. Inputs: metric units (g = 980.665 cm/s^2), ky = 0.1 g constant, the
// rigid block one way (not dual slope), the flexible ones linear elastic with H = 20 m, Vs = 200 m/s
// (T = 0.4 s), Vr = 200 m/s and soil damping 5 %, so a total damping of 25 % (SLAMMER adds its
// foundation term min(0.55016 (Vr/Vs)^-0.9904, 0.2) = 0.2). The records in g (the rigid block's in
// cm/s^2, as its DoubleList reads them). Printed in cm to 10 decimals; here in m.
// Nothing of SLAMMER is in this repository: these are its outputs.

namespace slidelab::testing {

struct SlammerReferenceCase {
  const char* record;  // file in data/records
  double dt;           // s, from data/records/index.csv
  // m, SLAMMER's result (it reports |s|): [analysis][polarity], analysis rigid, decoupled,
  // coupled; polarity normal, inverse.
  double displacement[3][2];
};

inline constexpr double kSlammerReferenceKy = 0.1;          // g
inline constexpr double kSlammerReferenceHeight = 20.0;     // m
inline constexpr double kSlammerReferenceVs = 200.0;        // m/s
inline constexpr double kSlammerReferenceDamping = 0.25;    // total: soil 0.05 + foundation 0.2

inline constexpr SlammerReferenceCase kSlammerReference[] = {
    {"CapeMendocino1992_PET-000", 0.02,
     {{0.354036902610, 0.264301408209}, {0.604228860070, 0.685605310231}, {0.524273063068, 0.659198064578}}},
    {"LomaPrieta1989_LGP-000", 0.005,
     {{1.494590778472, 1.690711608773}, {2.395136045671, 2.268204735426}, {1.992819127574, 1.900824332658}}},
    {"Northridge1994_RRS-228", 0.01,
     {{0.941160146982, 1.388150219625}, {2.000753598616, 1.296181099158}, {1.822639243225, 1.309106078831}}},
};

}  // namespace slidelab::testing
