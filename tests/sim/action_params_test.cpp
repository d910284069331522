// The engine reads parameters by their catalogue names: every action and domain of
// the catalogue fills its struct with nothing left unread or missing, a call that
// disagrees with the catalogue is an internal error, and the range rules are the
// parser's, with the parser's messages, at the call's SourceLocation.
#include <gtest/gtest.h>

#include "action_params.h"
#include "actions.h"
#include "arg_reader.h"
#include "check_ranges.h"
#include "sim_test_util.h"

namespace shardkit::sim::test {
namespace {

using K = ActionKind;
using D = DomainKind;

// A value of the parameter's type that every range rule accepts: vectors take the
// axes in turn (so two ends differ and three corners span a triangle), numbers 1.
Value sample(const detail::ParamSpec& p, int& vectors) {
  static const Vec3 axes[] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  switch (p.type) {
    case detail::ParamType::Number: return 1.0;
    case detail::ParamType::Vector: return axes[vectors++ % 3];
    case detail::ParamType::Flag: return true;
    case detail::ParamType::Domain: return arg(domain(D::Plane, {v3(0, 0, 0), v3(0, 1, 0)}));  // bounceable
  }
  return 0.0;
}

std::vector<Value> samples(const std::vector<detail::ParamSpec>& params) {
  std::vector<Value> values;
  int vectors = 0;
  for (const detail::ParamSpec& p : params) values.push_back(p.has_default ? p.default_value : sample(p, vectors));
  return values;
}

ActionCall sample_call(const detail::ActionInfo& info) {
  ActionCall call;
  call.kind = info.kind;
  call.args = samples(info.params);
  return call;
}

TEST(ActionParams, EveryCatalogueActionFillsItsStructByName) {
  for (const detail::ActionInfo& info : detail::action_catalogue()) {
    Result<detail::ActionParams> p = detail::read_action_params(sample_call(info), nullptr);
    EXPECT_TRUE(p.ok()) << info.name << ": " << (p.ok() ? "" : p.error().message);
  }
}

// And the engine runs each from its struct (a kind mapped to another kind's struct
// would fail here).
TEST(ActionParams, EveryCatalogueActionCompilesAndRuns) {
  for (const detail::ActionInfo& info : detail::action_catalogue()) {
    Result<detail::Simulation> sim = detail::Simulation::create(script({sample_call(info)}, 60, 10), {.seed = 1, .threads = 1});
    ASSERT_TRUE(sim.ok()) << info.name << ": " << sim.error().message;
    add_particle(sim->group(0), {0, 1, 0}, {0, -1, 0});
    add_particle(sim->group(0), {1, 2, 0}, {0, 0, 1});
    sim->step();
    sim->step();
  }
}

TEST(ActionParams, EveryCatalogueDomainIsReadByName) {
  for (const detail::DomainInfo& info : detail::domain_catalogue()) {
    DomainSpec spec;
    spec.kind = info.kind;
    spec.args = samples(info.params);
    if (info.kind == D::Union) spec.members = {domain(D::Point, {v3(0, 0, 0)})};
    Result<detail::Domain> d = detail::Domain::compile(spec, nullptr);
    if (info.kind == D::Pieces) {  // read, then refused for want of pieces: not an internal error
      ASSERT_FALSE(d.ok());
      EXPECT_EQ(d.error().message, "Pieces: there are no pieces in this simulation");
      continue;
    }
    EXPECT_TRUE(d.ok()) << info.name << ": " << (d.ok() ? "" : d.error().message);
  }
}

// Every rule names parameters its entry has (an unknown name would throw) and
// accepts the samples.
TEST(ActionParams, EveryRangeRuleNamesItsEntrysParameters) {
  for (const detail::ActionInfo& info : detail::action_catalogue())
    EXPECT_FALSE(detail::action_range_error(info, samples(info.params))) << info.name;
  for (const detail::DomainInfo& info : detail::domain_catalogue())
    EXPECT_FALSE(detail::domain_range_error(info, samples(info.params))) << info.name;
}

TEST(ActionParams, AnExtraOrMissingArgumentIsAnInternalError) {
  ActionCall extra = action(K::Gravity, {v3(0, -1, 0)});
  extra.args.push_back(2.0);
  Result<detail::ActionParams> e = detail::read_action_params(extra, nullptr);
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error().kind, ErrorKind::Internal);
  EXPECT_NE(e.error().message.find("Gravity: 2 arguments for its 1 parameters"), std::string::npos);

  ActionCall missing = action(K::Bounce, {0.1, 0.5, 0.0, arg(domain(D::Plane, {v3(0, 0, 0), v3(0, 1, 0)}))});
  missing.args.pop_back();
  Result<detail::ActionParams> m = detail::read_action_params(missing, nullptr);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().kind, ErrorKind::Internal);

  // Through the engine too: Simulation::create reports it, nothing is dropped.
  Result<detail::Simulation> sim = detail::Simulation::create(script({extra}), {.seed = 1, .threads = 1});
  ASSERT_FALSE(sim.ok());
  EXPECT_EQ(sim.error().kind, ErrorKind::Internal);
}

TEST(ActionParams, AWrongTypeIsAnInternalError) {
  ActionCall call = action(K::KillOld, {1.0});
  call.args[1] = 3.0;  // kill_less_than is a flag
  Result<detail::ActionParams> p = detail::read_action_params(call, nullptr);
  ASSERT_FALSE(p.ok());
  EXPECT_EQ(p.error().kind, ErrorKind::Internal);
  EXPECT_NE(p.error().message.find("kill_less_than"), std::string::npos);
}

// The reader follows the names, not the order: a catalogue entry listed in another
// order still gives each value to its parameter, and a name it lacks is loud.
TEST(ArgReader, ReadsByNameWhateverTheOrder) {
  const std::vector<detail::ParamSpec> reordered = {{"resilience", detail::ParamType::Number},
                                                    {"friction", detail::ParamType::Number}};
  const std::vector<Value> values = {0.5, 0.25};
  detail::ArgReader r("Bounce", reordered, values);
  EXPECT_EQ(r.number("friction"), 0.25);
  EXPECT_EQ(r.number("resilience"), 0.5);
  EXPECT_TRUE(r.finish().ok());

  detail::ArgReader unread("Bounce", reordered, values);
  (void)unread.number("friction");
  ASSERT_FALSE(unread.finish().ok());
  EXPECT_NE(unread.finish().error().message.find("never reads parameter 'resilience'"), std::string::npos);

  detail::ArgReader unknown("Bounce", reordered, values);
  (void)unknown.number("friction");
  (void)unknown.number("resilience");
  (void)unknown.number("fric_min_vel");
  ASSERT_FALSE(unknown.finish().ok());
  EXPECT_EQ(unknown.finish().error().kind, ErrorKind::Internal);
}

TEST(ActionParams, FieldsHoldTheirNamedValues) {
  ActionCall call = action(K::Explosion, {v3(1, 2, 3), 0.5, 40.0, 0.25, 1e-2, 8.0});
  Result<detail::ActionParams> p = detail::read_action_params(call, nullptr);
  ASSERT_TRUE(p.ok());
  const auto& e = std::get<detail::ExplosionParams>(*p);
  EXPECT_EQ(e.center, v3(1, 2, 3));
  EXPECT_EQ(e.radius, 0.5);
  EXPECT_EQ(e.magnitude, 40.0);
  EXPECT_EQ(e.sigma, 0.25);
  EXPECT_EQ(e.epsilon, 1e-2);
  EXPECT_EQ(e.velocity, 8.0);
}

// A Script built without the parser meets the parser's range rules, with the
// parser's words, at the call's location.
TEST(RangeChecks, TheEngineChecksWhatTheParserChecksAndSaysItAlike) {
  ActionCall blast = action(K::Explosion, {v3(0, 0, 0), 0.0, 40.0, 0.0});
  blast.at = {"blast.txt", 4, 5};
  Result<detail::Simulation> sim = detail::Simulation::create(script({blast}), {.seed = 1, .threads = 1});
  ASSERT_FALSE(sim.ok());
  EXPECT_EQ(sim.error().kind, ErrorKind::Input);
  EXPECT_EQ(sim.error().message, "blast.txt:4:5: Explosion: sigma must be > 0, got 0");
  Result<Script> parsed = parse_script("frames 1\ngroup g\n  Explosion (0,0,0) magnitude=40 sigma=0\nend\n", "blast.txt");
  ASSERT_FALSE(parsed.ok());
  const std::string& m = parsed.error().message;
  EXPECT_EQ(m.substr(0, m.find('\n')), "blast.txt:3:34: Explosion: sigma must be > 0, got 0");

  DomainSpec shell = domain(D::Sphere, {v3(0, 0, 0), 1.0, 2.0});
  shell.at = {"shell.txt", 7, 12};
  Result<detail::Domain> d = detail::Domain::compile(shell, nullptr);
  ASSERT_FALSE(d.ok());
  EXPECT_EQ(d.error().message, "shell.txt:7:12: Sphere: inner_radius must be <= outer_radius (1), got 2");
}

TEST(RangeChecks, SourceSettingsAreCheckedByTheEngineToo) {
  Script s = script({action(K::Move)});
  s.groups[0].source.mass = 0;
  s.groups[0].at = {"m.txt", 2, 1};
  Result<detail::Simulation> sim = detail::Simulation::create(s, {.seed = 1, .threads = 1});
  ASSERT_FALSE(sim.ok());
  EXPECT_EQ(sim.error().message, "m.txt:2:1: source: mass must be > 0, got 0");
}

TEST(SourceLocation, OneFormForEveryError) {
  EXPECT_EQ(located({"s.txt", 3, 7}, "boom"), "s.txt:3:7: boom");
  EXPECT_EQ(located({"<stdin>", 1, 1}, "boom"), "<stdin>:1:1: boom");
  EXPECT_EQ(located({"s.txt"}, "boom"), "s.txt: boom");
  EXPECT_EQ(located({"", 3, 7}, "boom"), "3:7: boom");
  EXPECT_EQ(located({}, "boom"), "boom");
}

}  // namespace
}  // namespace shardkit::sim::test
