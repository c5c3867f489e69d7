// biotill export liggghts: writes the case of a Hertz/SJKR/EPSD2 deck, and
// refuses the sample deck's EDEM laws (exit 2) naming the law and the pair.
#include <gtest/gtest.h>

#include <fstream>

#include "run_cli.hpp"

namespace fs = std::filesystem;
using biotill::test::run_cli;
using biotill::test::slurp;

TEST(ExportCli, LiggghtsCaseAndRefusal) {
  const fs::path dir = fs::temp_directory_path() / ("biotill_export_cli_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "deck.yaml") << R"(duration: 0.01
time_step: {dt: 1.0e-4}
materials:
  - {name: soil, density: 2600, youngs_modulus: 5.0e6, poisson_ratio: 0.37}
contacts:
  - {materials: [soil, soil], normal: hertz, cohesion: sjkr, rolling: epsd2, restitution: 0.22,
     rolling_friction: 0.28, cohesion_energy_density: 10540}
templates:
  - {name: s4, material: soil, radius: 0.004}
walls:
  - {type: box, min: [0, 0, 0], max: [0.1, 0.1, 0.1], material: soil}
insertions:
  - {template: s4, region: {type: box, min: [0.01, 0.01, 0.01], max: [0.09, 0.09, 0.05]}, count: 50}
)";
  auto r = run_cli("export liggghts " + (dir / "deck.yaml").string() + " --out " + (dir / "case").string());
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("50 particles, 100 steps"), std::string::npos) << r.out;
  const std::string s = slurp(dir / "case" / "in.deck");
  EXPECT_NE(s.find("pair_style gran model hertz tangential history cohesion sjkr rolling_friction epsd2"),
            std::string::npos);
  EXPECT_NE(slurp(dir / "case" / "particles.data").find("50 atoms"), std::string::npos);
  r = run_cli("export liggghts " + std::string(BIOTILL_SOURCE_DIR) + "/samples/dem/soil_bin_blade.yaml --out " +
              (dir / "refused").string());
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("'hysteretic_spring'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("[soil, soil]"), std::string::npos) << r.err;
  // sim --engine liggghts refuses the bundled-only options.
  r = run_cli("sim " + (dir / "deck.yaml").string() + " --out " + (dir / "o").string() +
              " --engine liggghts --steps 5");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_NE(r.err.find("--resume and --steps"), std::string::npos) << r.err;
  fs::remove_all(dir);
}
