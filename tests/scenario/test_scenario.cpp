// Tests of scenario files, parameter sets and initial-state files: good input and every bad-input
// case of the reference-model issue, each asserting the message names the key or line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "bogie/common/errors.h"
#include "bogie/jobs/model_registry.h"
#include "bogie/parameters/bogie_parameters.h"
#include "bogie/scenario/scenario.h"
#include "support/temp_dir.h"

using namespace bogie;
using ::testing::HasSubstr;

namespace {

std::string writeScenario(const test::TempDir& d, const std::string& text,
                          const std::string& name = "s.yaml") {
    test::writeLines(d.file(name), {text});
    return d.file(name);
}

std::string errorOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "<no error>";
}

}  // namespace

TEST(Scenario, ReadsAllKeys) {
    test::TempDir d;
    const auto p = writeScenario(d, R"(name: t
model: reference
parameters: corrected
table: report-equivalent
track: {radius_m: 1500, superelevation_deg: 2}
speed_mps: 35
end_time_s: 4
output_step_s: 0.002
initial: {q1: 0.001, beta_f: -0.5}
ramps: {speed_mps: {rate: 0.1}, radius_m: {rate: -20}, superelevation_deg: {rate: 0.2}}
solver: {name: sdirk, rtol: 1.0e-7, atol: 1.0e-9}
)");
    const Scenario s = loadScenario(p);
    EXPECT_EQ(s.parameters, "corrected");
    ASSERT_TRUE(s.radius_m.has_value());
    EXPECT_EQ(*s.radius_m, 1500);
    EXPECT_EQ(s.speedRate_mps2, 0.1);
    EXPECT_EQ(s.solver.name, "sdirk");
    // The report's solve() example: v = 35 + 0.1 t, R = 1500 - 20 t, superelevation 2 + 0.2 t deg.
    const OperatingPoint op = s.program().at(2.0);
    EXPECT_DOUBLE_EQ(op.speed_mps, 35.2);
    EXPECT_DOUBLE_EQ(1.0 / op.curvature_per_m, 1460.0);
    EXPECT_NEAR(op.superelevation_rad, 2.4 * M_PI / 180, 1e-15);
    const StateVector y = initialState(s, reportLayout(1.074));
    EXPECT_EQ(y[st::q1], 0.001);
    EXPECT_EQ(y[st::beta_f], -0.5);
    EXPECT_EQ(y[st::q2], 0.0);
}

TEST(Scenario, SetOverridesDottedKeys) {
    test::TempDir d;
    const auto p = writeScenario(d, "speed_mps: 30\nend_time_s: 1\n");
    const Scenario s = loadScenario(p, {"track.radius_m=2000", "speed_mps=50", "initial.q3=0.002"});
    EXPECT_EQ(*s.radius_m, 2000);
    EXPECT_EQ(s.speed_mps, 50);
    EXPECT_EQ(s.initialOverrides.at("q3"), 0.002);
}

// `parameter_overrides` in the file and `--set parameters.KEY=VALUE` replace values of the named
// set, the set's other values kept; `--set parameters=NAME` still names the set.
TEST(Scenario, ParameterOverrides) {
    test::TempDir d;
    const auto p = writeScenario(
        d, "speed_mps: 30\nend_time_s: 1\nparameter_overrides: {k1_N_per_m: 3.0e6}\n");
    const BogieParameters fromFile = effectiveParameters(loadScenario(p));
    const BogieParameters report = loadParameters("report");
    EXPECT_EQ(fromFile.k1_N_per_m, 3.0e6);
    EXPECT_EQ(fromFile.value("k1_N_per_m"), 3.0e6);
    EXPECT_EQ(fromFile.k2_N_per_m, report.k2_N_per_m);
    const BogieParameters fromSet = effectiveParameters(
        loadScenario(p, {"parameters.D6_N_m_s_per_rad=2.5e5", "parameters.k1_N_per_m=4e6"}));
    EXPECT_EQ(fromSet.D6_N_m_s_per_rad, 2.5e5);
    EXPECT_EQ(fromSet.k1_N_per_m, 4e6);  // --set wins over the file
    const Scenario corrected = loadScenario(p, {"parameters=corrected"});
    EXPECT_EQ(corrected.parameters, "corrected");
    EXPECT_EQ(effectiveParameters(corrected).k1_N_per_m, 3.0e6);
    EXPECT_EQ(effectiveParameters(corrected).G_Pa, loadParameters("corrected").G_Pa);
    // a key the set does not have: the scenario's line, the set, the closest keys
    const auto bad = writeScenario(
        d, "speed_mps: 30\nend_time_s: 1\nparameter_overrides:\n  k1_N_per_mm: 3.0e6\n", "b.yaml");
    const std::string msg = errorOf([&] { effectiveParameters(loadScenario(bad)); });
    EXPECT_THAT(msg, HasSubstr("b.yaml:4: parameter_overrides.k1_N_per_mm: the parameter set "
                               "'report'"));
    EXPECT_THAT(msg, HasSubstr("did you mean k1_N_per_m"));
    EXPECT_THAT(errorOf([&] { effectiveParameters(loadScenario(p, {"parameters.mu_=0.3"})); }),
                HasSubstr("(from --set parameters.mu_=...)"));
    EXPECT_THAT(errorOf([&] { loadScenario(p, {"parameters.mu=x"}); }),
                HasSubstr("must be a number"));
}

TEST(ScenarioBadInput, UnknownKeysNamed) {
    test::TempDir d;
    EXPECT_THAT(
        errorOf([&] { loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: 1\nspeed: 4\n")); }),
        ::testing::AllOf(HasSubstr(":3: unknown key 'speed' (allowed: "),
                         HasSubstr("); did you mean speed_mps")));
    EXPECT_THAT(
        errorOf([&] {
            loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: 1\ntrack: {radius: 9}\n"));
        }),
        HasSubstr("unknown key 'track.radius'"));
    // initial values are named by the model's state: checked against the model's layout, with
    // the scenario's line and the closest names
    const Scenario s =
        loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: 1\ninitial: {q99: 1}\n"));
    const std::string msg = errorOf([&] { initialState(s, reportLayout(1.074)); });
    EXPECT_THAT(msg, HasSubstr(":3: unknown key 'initial.q99' (did you mean q9"));
    EXPECT_THAT(msg, HasSubstr("initial values are the model's states (q1, q2"));
}

TEST(ScenarioBadInput, WrongTypes) {
    test::TempDir d;
    EXPECT_THAT(
        errorOf([&] { loadScenario(writeScenario(d, "speed_mps: fast\nend_time_s: 1\n")); }),
        HasSubstr(":1: key 'speed_mps': must be a number, got 'fast'"));
    EXPECT_THAT(errorOf([&] { loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: [1]\n")); }),
                HasSubstr("key 'end_time_s': must be a number"));
    EXPECT_THAT(errorOf([&] {
                    loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: 1\nmodel: foo\n"));
                }),
                HasSubstr("must be 'reference' or 'simbody'"));
}

TEST(ScenarioBadInput, OutOfRangePhysics) {
    test::TempDir d;
    EXPECT_THAT(errorOf([&] { loadScenario(writeScenario(d, "speed_mps: -3\nend_time_s: 1\n")); }),
                HasSubstr("key 'speed_mps': speed must be positive"));
    EXPECT_THAT(errorOf([&] { loadScenario(writeScenario(d, "speed_mps: 0\nend_time_s: 1\n")); }),
                HasSubstr("speed must be positive"));
    EXPECT_THAT(errorOf([&] {
                    loadScenario(writeScenario(
                        d, "speed_mps: 3\nend_time_s: 1\ntrack: {radius_m: -1000}\n"));
                }),
                HasSubstr("key 'track.radius_m': curve radius must be at least 100 m"));
    EXPECT_THAT(errorOf([&] {
                    loadScenario(writeScenario(
                        d, "speed_mps: 3\nend_time_s: 1\ntrack: {superelevation_deg: 12}\n"));
                }),
                HasSubstr("within +-10 deg"));
    EXPECT_THAT(
        errorOf([&] {
            loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: 1\noutput_step_s: 0\n"));
        }),
        HasSubstr("output step must be positive"));
    EXPECT_THAT(
        errorOf([&] {
            loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: 1\nsolver: {rtol: 0.5}\n"));
        }),
        HasSubstr("relative tolerance must lie in"));
    EXPECT_THAT(errorOf([&] {
                    loadScenario(writeScenario(
                        d, "speed_mps: 30\nend_time_s: 100\nramps: {speed_mps: {rate: -0.5}}\n"));
                }),
                HasSubstr("speed must stay positive"));
    EXPECT_THAT(errorOf([&] { loadScenario(writeScenario(d, "end_time_s: 1\n")); }),
                HasSubstr("missing required key 'speed_mps'"));
    EXPECT_THAT(errorOf([&] { loadScenario(d.file("missing.yaml")); }),
                HasSubstr("cannot open scenario file"));
    EXPECT_THAT(errorOf([&] { loadScenario(writeScenario(d, "speed_mps: [3\n")); }),
                HasSubstr("malformed YAML"));
}

TEST(ScenarioBadInput, MissingTableFile) {
    test::TempDir d;
    const Scenario s =
        loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: 1\ntable: /no/such/table.dat\n"));
    const std::string msg = errorOf([&] { buildModel(s); });
    EXPECT_THAT(msg, HasSubstr("/no/such/table.dat"));
    EXPECT_THAT(msg, HasSubstr("no such contact table file"));
    EXPECT_THAT(msg, HasSubstr("report-equivalent"));  // the message lists the known names
}

// A state file is read by column name: every state of the model must be there (a missing one is
// not taken as zero), and a row must have as many values as the header has columns.
TEST(ScenarioBadInput, InitialStateFileMissingColumnOrShortRow) {
    test::TempDir d;
    test::writeLines(d.file("short.csv"), {"t,q1,q2", "0,1,2"});
    const Scenario s = loadScenario(writeScenario(
        d, "speed_mps: 3\nend_time_s: 1\ninitial: {from: " + d.file("short.csv") + "}\n"));
    std::string msg = errorOf([&] { initialState(s, reportLayout(1.074)); });
    EXPECT_THAT(msg, HasSubstr(d.file("short.csv") + ":1: no column 'q3'"));
    EXPECT_THAT(msg, HasSubstr("probably from another model"));
    test::writeLines(d.file("cut.csv"), {"t,q1,q2", "0,1"});
    const Scenario s2 = loadScenario(writeScenario(
        d, "speed_mps: 3\nend_time_s: 1\ninitial: {from: " + d.file("cut.csv") + "}\n"));
    msg = errorOf([&] { initialState(s2, reportLayout(1.074)); });
    EXPECT_THAT(msg, HasSubstr(d.file("cut.csv") + ":2: the row has 2 values for the 3 columns"));
}

TEST(ParameterSets, ReportAndCorrectedDifferOnlyInG) {
    const BogieParameters r = loadParameters("report");
    const BogieParameters c = loadParameters("corrected");
    EXPECT_DOUBLE_EQ(r.G_Pa, 2.1e11 / (2 * (1 + 0.027)));
    EXPECT_DOUBLE_EQ(c.G_Pa, 2.1e11 / (2 * (1 + 0.27)));
    EXPECT_DOUBLE_EQ(r.m_x_kg(), 13578.45);
    // One set holds the steel for both the dynamics (G) and the contact tables (E, nu): in the
    // corrected set G = E/(2(1+nu)) exactly; the report set's G is the listing's, with Poisson's
    // ratio mistyped 0.027 for the 0.27 its tables are made with (README "Parameter sets").
    EXPECT_DOUBLE_EQ(c.G_Pa, c.E_Pa / (2 * (1 + c.nu)));
    EXPECT_DOUBLE_EQ(r.G_Pa, r.E_Pa / (2 * (1 + r.nu / 10)));
    EXPECT_DOUBLE_EQ(r.axleLoad_N(), 13578.45 * 9.82);
    ASSERT_EQ(r.values.size(), c.values.size());
    for (const auto& [key, v] : r.values) {
        if (key == "G_Pa") continue;
        EXPECT_EQ(v, c.value(key)) << key;
    }
}

TEST(ParameterSets, BadFiles) {
    test::TempDir d;
    auto text = test::readFile(BOGIE_TEST_DATA_DIR "/parameters/report.yaml");
    // A set may hold any keys; the reference model needs the report's and no others (a typo is
    // then caught with the closest names).
    test::writeLines(d.file("extra.yaml"), {text + "k7_N_per_m: 5\n"});
    const BogieParameters extra = loadParameters(d.file("extra.yaml"));
    EXPECT_EQ(extra.value("k7_N_per_m"), 5);
    const std::string k7Line =  // the appended line, after the file's own
        std::to_string(std::count(text.begin(), text.end(), '\n') + 1);
    EXPECT_THAT(errorOf([&] { extra.requireReportKeys("the reference model"); }),
                HasSubstr(":" + k7Line +
                          ": unknown parameter key 'k7_N_per_m' for the reference model (did "
                          "you mean k1_N_per_m"));
    auto noMass = text;
    noMass.replace(noMass.find("m_w_kg"), 6, "#m_w_kg");
    test::writeLines(d.file("nomass.yaml"), {noMass});
    EXPECT_THAT(errorOf([&] { loadParameters(d.file("nomass.yaml")).requireReportKeys("x"); }),
                HasSubstr("missing parameter 'm_w_kg' (wheelset mass) that x needs"));
    EXPECT_THAT(errorOf([&] { loadParameters(d.file("nomass.yaml")).value("m_w_kg"); }),
                HasSubstr("has no key 'm_w_kg'"));
    auto neg = text;
    neg.replace(neg.find("mu: 0.15"), 8, "mu: -0.1");
    test::writeLines(d.file("neg.yaml"), {neg});
    EXPECT_THAT(errorOf([&] { loadParameters(d.file("neg.yaml")); }),
                HasSubstr("'mu' must be positive"));
    EXPECT_THAT(errorOf([&] { loadParameters("no-such-set"); }),
                HasSubstr("corrected, dytsi-full-car, report"));
}

// The points of a sweep share one contact table per file (sharedTable): read once while the file
// is unchanged, read again once it changes (its size or modification time), never a stale copy.
// The table's content is checked by its interpolated row at y = 3 mm, the same either way.
TEST(ModelRegistry, ContactTablesAreReadOncePerUnchangedFile) {
    test::TempDir d;
    const std::string path = d.file("table.dat");
    std::filesystem::copy_file(BOGIE_SOURCE_DIR "/data/tables/report-equivalent.dat", path);
    const Scenario s =
        loadScenario(writeScenario(d, "speed_mps: 3\nend_time_s: 1\ntable: " + path + "\n"));
    const ModelSetup a = buildModel(s), b = buildModel(s);
    EXPECT_EQ(a.table.get(), b.table.get()) << "two models of one table file read it twice";
    EXPECT_EQ(sharedTable(path).get(), a.table.get());
    {
        std::ofstream edit(path, std::ios::app);
        edit << "# edited\n";
    }
    const auto reread = sharedTable(path);
    EXPECT_NE(reread.get(), a.table.get()) << "a changed file was not read again";
    const RsgeoRow r0 = a.table->interpolate(3e-3, Interpolation::Linear);
    const RsgeoRow r1 = reread->interpolate(3e-3, Interpolation::Linear);
    EXPECT_EQ(r0.r_m, r1.r_m);
    EXPECT_EQ(r0.delta_rad, r1.delta_rad);
    EXPECT_EQ(buildModel(s).table.get(), reread.get());
}
