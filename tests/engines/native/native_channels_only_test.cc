// Simulation::channels_only (the calibration's model runs): the native exact solver skips the peaks
// between rows and the energy integrals, and its rows' channels must be the very numbers of a full
// run (the reference: the same engine with the flag off), bit for bit: the flag only removes work
// that writes to nothing the state, the switches or the channels read.
#include <gtest/gtest.h>

#include <string>

#include "engines/api/engine_registry.h"
#include "tests/support/test_scenarios.h"

namespace slidelab {
namespace {

using testing::ReferenceStudy;
using testing::SetSine;

void ExpectSameChannels(const std::string& engine, Scenario s) {
  SCOPED_TRACE(engine);
  const Result full = EngineRegistry::Global().Get(engine).Run(s);
  s.simulation.channels_only = true;
  const Result channels = EngineRegistry::Global().Get(engine).Run(s);
  ASSERT_EQ(full.channels.size(), channels.channels.size());
  ASSERT_EQ(full.rows(), channels.rows());
  ASSERT_GT(full.events.size(), 4u);  // the case slides back and forth: the switches are exercised
  ASSERT_EQ(full.events.size(), channels.events.size());
  for (std::size_t e = 0; e < full.events.size(); ++e) {
    EXPECT_EQ(full.events[e].time, channels.events[e].time) << "event " << e;
    EXPECT_EQ(full.events[e].kind, channels.events[e].kind) << "event " << e;
  }
  for (std::size_t c = 0; c < full.channels.size(); ++c) {
    const std::string& name = full.channels[c].name;
    const bool energy = name.rfind("energy_", 0) == 0;
    int differing = 0;
    for (std::size_t r = 0; r < full.rows(); ++r) {
      // Tolerance 0: the same operations on the same state give the same bits.
      if (energy ? channels.columns[c][r] != 0.0 : channels.columns[c][r] != full.columns[c][r]) ++differing;
    }
    EXPECT_EQ(differing, 0) << name << (energy ? " is not 0 in every row" : " differs from the full run's");
  }
}

TEST(NativeChannelsOnly, RowsAreTheFullRunsBitForBitWithoutPeaksOrEnergies) {
  // The free study body on 6 s of the study's 1.4 Hz sine (1 s ramp): stick-slip both ways.
  Scenario s = ReferenceStudy("free");
  SetSine(&s, 1.4, 4.5, 6.0, 1.0, 1.0);
  s.simulation.output_dt = 0.001;
  for (const std::string engine : {"coupled", "decoupled", "newmark"}) ExpectSameChannels(engine, s);
}

}  // namespace
}  // namespace slidelab
