// Every number with a unit says it (docs/store.md, "Layout of an artifact"): tables and fits take
// the unit of every column and value and refuse one left out; the state's datasets carry theirs;
// the layout and the units enter the content hash, and content without them hashes as before.

#include <gtest/gtest.h>

#include <string>

#include "store/FitResult.h"
#include "store/StateIO.h"
#include "store/Table.h"

namespace fj::store {
namespace {

std::string unit_of(const Content& c, const std::string& path) {
  const AttributeValue* u = c.attribute(path, "unit");
  return u && std::holds_alternative<std::string>(*u) ? std::get<std::string>(*u) : "";
}

TEST(Units, ATableTakesTheUnitOfEveryColumnAndRefusesOneLeftOut) {
  Table t({"time", "shear_stress"});
  t.add_row({1.0, 2e-7});
  Content c;
  put_table(c, "observables/shear", t, {{"time", "tau"}, {"shear_stress", "k_n"}});
  EXPECT_EQ(unit_of(c, "observables/shear/time"), "tau");
  EXPECT_EQ(unit_of(c, "observables/shear/shear_stress"), "k_n");
  Content d;
  EXPECT_THROW(put_table(d, "observables/shear", t, {{"time", "tau"}}), std::logic_error)
      << "shear_stress has no unit";
  EXPECT_THROW(put_table(d, "observables/shear", t,
                         {{"time", "tau"}, {"shear_stress", "k_n"}, {"strain", "1"}}),
               std::logic_error)
      << "a unit for a column the table does not hold";
  EXPECT_TRUE(d.datasets().empty()) << "nothing written before the check";
}

TEST(Units, AFitTakesTheUnitOfEveryValue) {
  FitResult f;
  f.add("G0", 0.3, 0.01);
  f.add("a", 0.5, 0.1);
  Content c;
  put_fit(c, "fit/line", f, {{"G0", "k_n"}, {"a", "1"}});
  EXPECT_EQ(unit_of(c, "fit/line/G0"), "k_n");
  EXPECT_EQ(unit_of(c, "fit/line/a"), "1");
  EXPECT_EQ(get_fit(c, "fit/line").at("G0").error, 0.01);
  Content d;
  EXPECT_THROW(put_fit(d, "fit/line", f, {{"G0", "k_n"}}), std::logic_error);
}

TEST(Units, TheStateSaysTheUnitOfEveryRealNumber) {
  dem::SystemState s;
  s.particles.add(0.5, 0.5, 1.0);
  s.box.L = 4.0;
  s.box.strain = 1e-3;
  Content c;
  put_state(c, s, "states/0/");
  for (const auto& [path, ds] : c.datasets())
    if (std::holds_alternative<std::vector<double>>(ds.data))
      EXPECT_NE(unit_of(c, path), "") << path << " has no unit";
  EXPECT_EQ(unit_of(c, "states/0/particles/all/position"), "d0");
  EXPECT_EQ(unit_of(c, "states/0/particles/all/momentum"), "m0 d0/tau");
  EXPECT_EQ(unit_of(c, "states/0/particles/all/spin"), "1/tau");
  EXPECT_EQ(unit_of(c, "states/0/clock/dt"), "tau");
}

TEST(Units, TheLayoutAndTheUnitsEnterTheContentHashAndTheirAbsenceKeepsTheOldOne) {
  Content plain;
  plain.put("x", std::vector<double>{1.0, 2.0});
  const std::string before = content_hash(plain);
  Content laid = plain;
  laid.set_layout("shear 1");
  EXPECT_NE(content_hash(laid), before);
  laid.set_layout("");
  EXPECT_EQ(content_hash(laid), before) << "no layout: the hash of a file written before them";
  Content with_unit = plain;
  with_unit.set_unit("x", "d0");
  EXPECT_NE(content_hash(with_unit), before);
}

}  // namespace
}  // namespace fj::store
