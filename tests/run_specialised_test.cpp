// run_case flies a case of the paper's model alone (flies_the_paper_model:
// the table, the paper's equations, the constant density, no pitch damping,
// no controls, no guidance) in double with a simulator that compiles
// nothing else in (PaperModel). Every shipped case, and a few changed to
// leave the paper's model, gives the same bits either way; each option
// beyond the paper's model leaves the specialised path.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <set>
#include <string>

#include "run_case.hpp"
#include "test_support.hpp"

namespace chutedyn::test {
namespace {

void expect_the_same_run(const host::Case& c, const std::string& what) {
  host::RunOptions specialised, any;
  any.force_any_case_model = true;
  host::RunOutput a, b;
  std::string ea, eb;
  const host::RunStatus sa = host::run_case(c, specialised, a, ea);
  const host::RunStatus sb = host::run_case(c, any, b, eb);
  ASSERT_EQ(sa, sb) << what << ": " << ea << " / " << eb;
  EXPECT_EQ(ea, eb) << what;
  ASSERT_EQ(a.rows.size(), b.rows.size()) << what;
  for (std::size_t i = 0; i < a.rows.size(); ++i)
    ASSERT_EQ(std::memcmp(a.rows[i].data(), b.rows[i].data(), sizeof(a.rows[i])), 0)
        << what << ": row " << i;
  EXPECT_EQ(a.steps, b.steps) << what;
  EXPECT_EQ(a.wind_flags, b.wind_flags) << what;
}

TEST(RunSpecialised, ThePaperModelsSimulatorGivesTheSameBitsForEveryCase) {
  std::set<std::string> paper;
  int cases = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::string(CHUTEDYN_SOURCE_DIR) + "/examples/cases")) {
    if (entry.path().extension() != ".json") continue;
    host::Case c;
    std::string error;
    ASSERT_TRUE(host::load_case(entry.path().string(), c, error)) << error;
    ++cases;
    if (host::flies_the_paper_model(c)) paper.insert(entry.path().stem().string());
    expect_the_same_run(c, entry.path().filename().string());
  }
  EXPECT_GE(cases, 12);
  // The wind cases and the reference drops fly the paper's model; the
  // steerable, guided and drive-slot cases do not (their controls).
  for (const char* name : {"aeroconical-still-air", "aeroconical-shear", "flat-circular-gust",
                           "flat-circular-turbulence-severe"})
    EXPECT_EQ(paper.count(name), 1u) << name;
  for (const char* name :
       {"aeroconical-steerable", "aeroconical-guided", "aeroconical-drive-slots"})
    EXPECT_EQ(paper.count(name), 0u) << name;
}

TEST(RunSpecialised, EachOptionBeyondThePapersModelLeavesTheSpecialisedPath) {
  host::Case base;
  std::string error;
  ASSERT_TRUE(host::load_case(case_path("aeroconical-shear.json"), base, error)) << error;
  ASSERT_TRUE(host::flies_the_paper_model(base));
  host::Case damped = base;
  damped.params.canopy.pitch_damping = -0.3;
  EXPECT_FALSE(host::flies_the_paper_model(damped));
  host::Case kirchhoff = base;
  kirchhoff.params.equations_of_motion = EquationsOfMotion::kirchhoff;
  EXPECT_FALSE(host::flies_the_paper_model(kirchhoff));
  host::Case standard = base;
  standard.params.environment.atmosphere = AtmosphereModel::us1976;
  EXPECT_FALSE(host::flies_the_paper_model(standard));
  host::Case gridded = base;
  gridded.grid.resize(1);
  EXPECT_FALSE(host::flies_the_paper_model(gridded));
  host::Case guided = base;
  guided.guidance.enabled = true;
  EXPECT_FALSE(host::flies_the_paper_model(guided));
  host::Case steered = base;
  steered.controls.channels.resize(1);
  EXPECT_FALSE(host::flies_the_paper_model(steered));
}

}  // namespace
}  // namespace chutedyn::test
