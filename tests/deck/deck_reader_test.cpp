// The reader of original MILSTOL decks: the report's sample deck, the dialects
// and sequencing rules, and the syntax and structure errors (docs/deck-format.md).
#include "milstol/deck/deck_reader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "milstol/reference_case.hpp"
#include "milstol/solver.hpp"

namespace {

using milstol::AircraftDefinition;
using milstol::DayType;
using milstol::deck::Deck;
using milstol::deck::DeckError;
using milstol::deck::DeckRun;
using milstol::deck::read_deck;

std::string read_file(const std::string& relative_path) {
  std::ifstream in(std::string(MILSTOL_TEST_DATA_DIR) + "/" + relative_path, std::ios::binary);
  EXPECT_TRUE(in.good()) << relative_path;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

const Deck& sample_deck() {
  static const Deck deck = read_deck(read_file("sample-deck.txt"));
  return deck;
}

// Reads `text`, which must fail on `line` with `message` (what() is "line N: message").
void expect_error(const std::string& text, int line, const std::string& message) {
  try {
    read_deck(text);
    ADD_FAILURE() << "no error; expected line " << line << ": " << message;
  } catch (const DeckError& e) {
    EXPECT_EQ(e.line(), line) << e.what();
    EXPECT_EQ(e.message(), message);
    EXPECT_EQ(std::string(e.what()), "line " + std::to_string(line) + ": " + message);
  }
}

void expect_takeoff_rules_eq(const milstol::TakeoffRules& a, const milstol::TakeoffRules& b) {
  EXPECT_EQ(a.flap_deg, b.flap_deg);
  EXPECT_EQ(a.liftoff_speed_ratio, b.liftoff_speed_ratio);
  EXPECT_EQ(a.liftoff_load_factor_increment, b.liftoff_load_factor_increment);
  EXPECT_EQ(a.rolling_friction, b.rolling_friction);
  EXPECT_EQ(a.braking_friction, b.braking_friction);
  EXPECT_EQ(a.vmcg_kt, b.vmcg_kt);
  EXPECT_EQ(a.vmca_kt, b.vmca_kt);
  EXPECT_EQ(a.rotation_rate_dps, b.rotation_rate_dps);
  EXPECT_EQ(a.reaction_time_s, b.reaction_time_s);
  EXPECT_EQ(a.braking_delay_s, b.braking_delay_s);
}

void expect_landing_rules_eq(const milstol::LandingRules& a, const milstol::LandingRules& b) {
  EXPECT_EQ(a.flap_deg, b.flap_deg);
  EXPECT_EQ(a.obstacle_height_ft, b.obstacle_height_ft);
  EXPECT_EQ(a.rotation_rate_dps, b.rotation_rate_dps);
  EXPECT_EQ(a.brake_delay_s, b.brake_delay_s);
  EXPECT_EQ(a.dumper_delay_s, b.dumper_delay_s);
  EXPECT_EQ(a.reverse_delay_s, b.reverse_delay_s);
  EXPECT_EQ(a.approach_speed_ratio, b.approach_speed_ratio);
  EXPECT_EQ(a.obstacle_load_factor_increment, b.obstacle_load_factor_increment);
  EXPECT_EQ(a.touchdown_load_factor_increment, b.touchdown_load_factor_increment);
  EXPECT_EQ(a.rolling_friction, b.rolling_friction);
  EXPECT_EQ(a.braking_friction, b.braking_friction);
  EXPECT_EQ(a.glide_slope_deg, b.glide_slope_deg);
  EXPECT_EQ(a.max_sink_rate_fps, b.max_sink_rate_fps);
  EXPECT_EQ(a.vmcg_kt, b.vmcg_kt);
  EXPECT_EQ(a.vmca_kt, b.vmca_kt);
}

milstol::Conditions first_conditions(const DeckRun& run) {
  return {run.weights_lb.at(0), run.runway_altitudes_ft.at(0), run.headwind_kt, run.atmosphere};
}

// ------------------------------------------------------------ the sample

TEST(DeckSample, GivesATakeoffThenALandingOverTheSameMatrix) {
  const Deck& deck = sample_deck();
  ASSERT_EQ(deck.runs.size(), 2u);
  EXPECT_EQ(deck.runs[0].kind, DeckRun::Kind::takeoff);
  EXPECT_EQ(deck.runs[1].kind, DeckRun::Kind::landing);
  EXPECT_EQ(deck.runs[0].line, 1);
  EXPECT_EQ(deck.runs[1].line, 56);
  for (const DeckRun& run : deck.runs) {
    EXPECT_EQ(run.weights_lb, std::vector<double>{135000.0});
    EXPECT_EQ(run.runway_altitudes_ft, std::vector<double>{2500.0});
    EXPECT_EQ(run.headwind_kt, 0.0);
    EXPECT_EQ(run.atmosphere.day, DayType::hot);
  }
}

TEST(DeckSample, ReadsTheTitleCards) {
  const Deck& deck = sample_deck();
  EXPECT_EQ(deck.engine_id, "GE 13-F28 ENGINE");
  EXPECT_EQ(deck.title1, "SAMPLE CASE");
  EXPECT_EQ(deck.title2, "FOR AN EXTERNALLY BLOWN FLAP CONFIGURATION");
  EXPECT_EQ(deck.runs[0].aircraft.name, "GE 13-F28 ENGINE   SAMPLE CASE");
}

TEST(DeckSample, RulesAreTheReferenceRules) {
  const Deck& deck = sample_deck();
  expect_takeoff_rules_eq(deck.runs[0].takeoff_rules, milstol::reference::sample_takeoff_rules());
  expect_landing_rules_eq(deck.runs[1].landing_rules, milstol::reference::sample_landing_rules());
  EXPECT_EQ(deck.runs[0].takeoff_rules.flap_deg, 25.0);
  EXPECT_EQ(deck.runs[1].landing_rules.flap_deg, 50.0);
}

TEST(DeckSample, MergedAircraftIsTheReferenceAircraft) {
  AircraftDefinition merged = milstol::deck::merged_aircraft(sample_deck());
  const AircraftDefinition reference = milstol::reference::sample_aircraft();
  merged.name = reference.name;
  EXPECT_EQ(merged, reference);
  EXPECT_EQ(merged.takeoff_limits, (milstol::AlphaLimits{27.0, 20.0, 20.0}));
  EXPECT_EQ(merged.landing_limits, (milstol::AlphaLimits{24.0, 18.0, 20.0}));
}

TEST(DeckSample, EachRunCarriesTheLimitsInForceForBothPhases) {
  const Deck& deck = sample_deck();
  const milstol::AlphaLimits takeoff{27.0, 20.0, 20.0}, landing{24.0, 18.0, 20.0};
  EXPECT_EQ(deck.runs[0].aircraft.takeoff_limits, takeoff);
  EXPECT_EQ(deck.runs[0].aircraft.landing_limits, takeoff);
  EXPECT_EQ(deck.runs[1].aircraft.takeoff_limits, landing);
  EXPECT_EQ(deck.runs[1].aircraft.landing_limits, landing);
  // The second AERT1 changes only the limits: the tables persist.
  EXPECT_EQ(deck.runs[1].aircraft.aero_tables, deck.runs[0].aircraft.aero_tables);
  EXPECT_EQ(deck.runs[1].aircraft.propulsion, deck.runs[0].aircraft.propulsion);
}

TEST(DeckSample, TakeoffRunSolvesToTheReportsV1) {
  const DeckRun& run = sample_deck().runs[0];
  const auto aircraft = milstol::Aircraft::build(run.aircraft);
  const milstol::TakeoffResult result = milstol::solve_takeoff(*aircraft, first_conditions(run), run.takeoff_rules);
  EXPECT_EQ(result.status, milstol::TakeoffStatus::balanced);
  EXPECT_NEAR(result.v1_kt, 82.49, 0.05);
}

TEST(DeckSample, LandingRunSolvesToTheReportsApproachSpeed) {
  const DeckRun& run = sample_deck().runs[1];
  const auto aircraft = milstol::Aircraft::build(run.aircraft);
  const milstol::LandingResult result = milstol::solve_landing(*aircraft, first_conditions(run), run.landing_rules);
  EXPECT_NEAR(result.approach_speed_kt, 78.05, 0.05);
}

TEST(DeckSample, OtherDialectsReadTheSame) {
  const Deck dialects = read_deck(read_file("decks/sample-dialects.txt"));
  const Deck& sample = sample_deck();
  ASSERT_EQ(dialects.runs.size(), 2u);
  EXPECT_EQ(dialects.engine_id, sample.engine_id);
  EXPECT_EQ(dialects.title1, sample.title1);
  EXPECT_EQ(dialects.title2, sample.title2);
  for (std::size_t i = 0; i < 2; ++i) {
    const DeckRun& a = dialects.runs[i];
    const DeckRun& b = sample.runs[i];
    EXPECT_EQ(a.kind, b.kind);
    EXPECT_EQ(a.aircraft, b.aircraft);
    EXPECT_EQ(a.weights_lb, b.weights_lb);
    EXPECT_EQ(a.runway_altitudes_ft, b.runway_altitudes_ft);
    EXPECT_EQ(a.headwind_kt, b.headwind_kt);
    EXPECT_EQ(a.atmosphere.day, b.atmosphere.day);
    expect_takeoff_rules_eq(a.takeoff_rules, b.takeoff_rules);
    expect_landing_rules_eq(a.landing_rules, b.landing_rules);
  }
}

// -------------------------------------------------------------- values

TEST(DeckValues, FortranNumberForms) {
  const Deck deck = read_deck(
      "$MAIN NWT=6, WTL=135000.,-4.,.40,1.E-3,1.5D0,+7, NHF=1, HFL=2.5e3, INSEQ=7, EXSEQ=5 $\n");
  ASSERT_EQ(deck.runs.size(), 1u);
  EXPECT_EQ(deck.runs[0].weights_lb, (std::vector<double>{135000.0, -4.0, 0.40, 1.0e-3, 1.5, 7.0}));
  EXPECT_EQ(deck.runs[0].runway_altitudes_ft, std::vector<double>{2500.0});
}

TEST(DeckValues, RepeatCountsAndSubscripts) {
  const Deck deck = read_deck(
      "$MAIN NWT=5, WTL=5*1000., WTL(2)=2000.,3000., WTL(5)=5000. NHF=3, HFL=3*0., INSEQ=7, EXSEQ=5 $\n");
  EXPECT_EQ(deck.runs[0].weights_lb, (std::vector<double>{1000.0, 2000.0, 3000.0, 1000.0, 5000.0}));
  EXPECT_EQ(deck.runs[0].runway_altitudes_ft, (std::vector<double>{0.0, 0.0, 0.0}));
}

TEST(DeckValues, TheMatrixListsTakeTheFirstNwtAndNhfValues) {
  const Deck deck = read_deck("$MAIN NWT=2, WTL=1.,2.,3., NHF=1, HFL=10.,20., INSEQ=7, EXSEQ=6 $\n");
  EXPECT_EQ(deck.runs[0].weights_lb, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(deck.runs[0].runway_altitudes_ft, std::vector<double>{10.0});
}

TEST(DeckValues, RealsWithIntegralValuesAreReadForIntegers) {
  const Deck deck = read_deck(
      "$MAIN NWT=1., WTL=1., NHF=1.0, HFL=0., IATM=3.E0, INSEQ=3.,7., EXSEQ=5. $\n"
      "$AERT1 NX=10., XC=10*1., NY=1, YC=0., NZ=1, ZC=0., CLA=10*0., CDA=10*0., JFIG=2. $\n");
  ASSERT_EQ(deck.runs.size(), 1u);
  EXPECT_EQ(deck.runs[0].atmosphere.day, DayType::hot);
  EXPECT_EQ(deck.runs[0].aircraft.aero_tables.alpha_deg.size(), 10u);
  EXPECT_EQ(deck.runs[0].aircraft.configuration, milstol::Configuration::externally_blown_flap);
}

TEST(DeckValues, NamesAreCaseInsensitive) {
  const Deck deck = read_deck(
      "$main nwt=1, Wtl=9., nhf=1, hfl=0., iatm=5, temp=80., inseq=5,7, exseq=5 $\n"
      "&takeof1 vmcgk=61. &end\n");
  ASSERT_EQ(deck.runs.size(), 1u);
  EXPECT_EQ(deck.runs[0].weights_lb, std::vector<double>{9.0});
  EXPECT_EQ(deck.runs[0].takeoff_rules.vmcg_kt, 61.0);
  EXPECT_EQ(deck.runs[0].atmosphere.day, DayType::user_temperature);
  EXPECT_EQ(deck.runs[0].atmosphere.temperature_F, 80.0);
}

TEST(DeckValues, TemfIsAnotherNameForTemp) {
  const Deck deck = read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., IATM=5, TEMF=-20., INSEQ=7, EXSEQ=5 $\n");
  EXPECT_EQ(deck.runs[0].atmosphere.temperature_F, -20.0);
  // TEMP is used only with IATM 5.
  const Deck hot = read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., IATM=3, TEMP=80., INSEQ=7, EXSEQ=5 $\n");
  EXPECT_EQ(hot.runs[0].atmosphere.day, DayType::hot);
  EXPECT_EQ(hot.runs[0].atmosphere.temperature_F, milstol::AtmosphereSpec{}.temperature_F);
}

TEST(DeckValues, IatmSelectsTheDay) {
  const DayType days[] = {DayType::standard, DayType::tropic, DayType::polar,
                          DayType::hot,      DayType::cold,   DayType::user_temperature};
  for (int iatm = 0; iatm <= 5; ++iatm) {
    const Deck deck = read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., IATM=" + std::to_string(iatm) +
                                ", INSEQ=7, EXSEQ=5 $\n");
    EXPECT_EQ(deck.runs[0].atmosphere.day, days[iatm]) << iatm;
  }
  // No IATM: the standard day; IATM 5 without TEMP: 0 deg F, as the listing.
  EXPECT_EQ(read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5 $").runs[0].atmosphere.day,
            DayType::standard);
  const Deck user = read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., IATM=5, INSEQ=7, EXSEQ=5 $");
  EXPECT_EQ(user.runs[0].atmosphere.temperature_F, 0.0);
}

TEST(DeckValues, DefaultsAreTheListingsDataStatements) {
  const Deck deck = read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5,6 $\n");
  ASSERT_EQ(deck.runs.size(), 2u);
  expect_takeoff_rules_eq(deck.runs[0].takeoff_rules, milstol::TakeoffRules{});
  expect_landing_rules_eq(deck.runs[1].landing_rules, milstol::LandingRules{});
  const AircraftDefinition& a = deck.runs[0].aircraft;
  EXPECT_EQ(a.propulsion, milstol::PropulsionData{});
  EXPECT_EQ(a.wing_area_ft2, 0.0);
  EXPECT_EQ(static_cast<int>(a.configuration), 0);  // JFIG never given: validate() refuses it
  EXPECT_EQ(a.name, "");
}

TEST(DeckValues, ThrustTablesAndCodes) {
  const Deck deck = read_deck(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=4,7, EXSEQ=5 $\n"
      "$THT1 N=2, VKS=0.,100., THST=2*1., RDRG=2*2., TIDL=2*3., TSLT=2*4., TREV=2*-5., DWME=2*6.,\n"
      "  THID=3., ENGNO=2., SCALE=1.5, NENG=2 $\n");
  const milstol::PropulsionData& p = deck.runs[0].aircraft.propulsion;
  EXPECT_EQ(p.airspeed_kt, (std::vector<double>{0.0, 100.0}));
  EXPECT_EQ(p.max_gross_thrust_lb, (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(p.ram_drag_lb, (std::vector<double>{2.0, 2.0}));
  EXPECT_EQ(p.idle_gross_thrust_lb, (std::vector<double>{3.0, 3.0}));
  EXPECT_EQ(p.slot_thrust_lb, (std::vector<double>{4.0, 4.0}));
  EXPECT_EQ(p.reverse_thrust_lb, (std::vector<double>{-5.0, -5.0}));
  EXPECT_EQ(p.windmill_drag_lb, (std::vector<double>{6.0, 6.0}));
  EXPECT_EQ(p.thrust_incidence_deg, 3.0);
  EXPECT_EQ(p.engine_count, 2.0);
  EXPECT_EQ(p.scale, 1.5);
  EXPECT_EQ(p.reverse_mode, milstol::ReverseMode::engine_out_symmetric);
}

TEST(DeckValues, AeroScalarsAndConfigurations) {
  const Deck deck = read_deck(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=3,7, EXSEQ=5 $\n"
      "$AERT1 S=1., BW=2., C4HT=3., WINCD=4., FBP=5., DCLSP=6., DCDSP=7., EODCL=8., EODCD=9., JFIG=3 $\n");
  const AircraftDefinition& a = deck.runs[0].aircraft;
  EXPECT_EQ(a.configuration, milstol::Configuration::internally_blown_flap);
  EXPECT_EQ(a.wing_area_ft2, 1.0);
  EXPECT_EQ(a.wing_span_ft, 2.0);
  EXPECT_EQ(a.quarter_chord_height_ft, 3.0);
  EXPECT_EQ(a.wing_incidence_deg, 4.0);
  EXPECT_EQ(a.flat_plate_drag_area_ft2, 5.0);
  EXPECT_EQ(a.lift_dumpers, (milstol::CoefficientIncrement{6.0, 7.0}));
  EXPECT_EQ(a.engine_out_controls, (milstol::CoefficientIncrement{8.0, 9.0}));
}

// ----------------------------------------------------------- sequencing

TEST(DeckSequence, DflpIsOneVariableForTakeoffAndLanding) {
  // Never set: 25 for a takeoff, 60 for a landing.
  const Deck defaults = read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5,6 $\n");
  EXPECT_EQ(defaults.runs[0].takeoff_rules.flap_deg, 25.0);
  EXPECT_EQ(defaults.runs[1].landing_rules.flap_deg, 60.0);

  // LAND1 read after TAKEOF1: the takeoff that follows flies the landing flap.
  const Deck deck = read_deck(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,7, EXSEQ=5,6,7 $\n"
      "$TAKEOF1 DFLP=20. $\n"
      "$MAIN INSEQ=6,7, EXSEQ=5,6,7 $\n"
      "$LAND1 DFLP=45. $\n"
      "$MAIN INSEQ=5,7, EXSEQ=6,8 $\n"
      "$TAKEOF1 VSC=1.1 $\n");
  ASSERT_EQ(deck.runs.size(), 5u);
  EXPECT_EQ(deck.runs[0].takeoff_rules.flap_deg, 20.0);
  EXPECT_EQ(deck.runs[1].landing_rules.flap_deg, 20.0);
  EXPECT_EQ(deck.runs[2].takeoff_rules.flap_deg, 45.0);
  EXPECT_EQ(deck.runs[3].landing_rules.flap_deg, 45.0);
  // A TAKEOF1 without DFLP leaves it alone.
  EXPECT_EQ(deck.runs[4].landing_rules.flap_deg, 45.0);
}

TEST(DeckSequence, ValuesPersistAcrossCases) {
  const Deck deck = read_deck(
      "$MAIN NWT=2, WTL=1.,2., NHF=1, HFL=0., VWK=10., INSEQ=5,7, EXSEQ=5,7 $\n"
      "$TAKEOF1 VMCGK=60., VMCAK=70. $\n"
      "$MAIN WTL(2)=3., INSEQ=5,7 $\n"
      "$TAKEOF1 VMCAK=75. $\n");
  ASSERT_EQ(deck.runs.size(), 2u);
  EXPECT_EQ(deck.runs[1].weights_lb, (std::vector<double>{1.0, 3.0}));
  EXPECT_EQ(deck.runs[1].headwind_kt, 10.0);
  EXPECT_EQ(deck.runs[1].takeoff_rules.vmcg_kt, 60.0);
  EXPECT_EQ(deck.runs[1].takeoff_rules.vmca_kt, 75.0);
  EXPECT_EQ(deck.runs[1].line, 3);
}

TEST(DeckSequence, TakeoffAndLandingVariablesWithTheSameNameAreSeparate) {
  const Deck deck = read_deck(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,6,4,7, EXSEQ=5 $\n"
      "$TAKEOF1 RCOEF=0.02, VMCGK=50. $\n"
      "$LAND1 RCOEF=0.03, VMCGK=40., TREV=1.5 $\n"
      "$THT1 N=1, VKS=0., THST=1., RDRG=0., TIDL=0., TREV=-9. $\n");
  const DeckRun& run = deck.runs[0];
  EXPECT_EQ(run.takeoff_rules.rolling_friction, 0.02);
  EXPECT_EQ(run.landing_rules.rolling_friction, 0.03);
  EXPECT_EQ(run.takeoff_rules.vmcg_kt, 50.0);
  EXPECT_EQ(run.landing_rules.vmcg_kt, 40.0);
  EXPECT_EQ(run.landing_rules.reverse_delay_s, 1.5);
  EXPECT_EQ(run.aircraft.propulsion.reverse_thrust_lb, std::vector<double>{-9.0});
}

TEST(DeckSequence, TheJobEndsWhenExseqRunsOutOrTheDeckEndsAfterASeven) {
  EXPECT_EQ(read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5,6 $\n$MAIN $\n").runs.size(), 2u);
  EXPECT_EQ(read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5,7 $\n\n* done\n").runs.size(), 1u);
  EXPECT_EQ(read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=8,5 $\n").runs.size(), 0u);
  EXPECT_EQ(read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7 $\n").runs.size(), 0u);
  // INSEQ 8 is the end of the job too, as in the listing's GO TO.
  EXPECT_EQ(read_deck("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=8, EXSEQ=5 $\n").runs.size(), 0u);
}

TEST(DeckSequence, TitleCardsAreReadVerbatimWhereInseqSaysSo) {
  const Deck deck = read_deck(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=2,7, EXSEQ=5,7 $\n"
      "XENGINE ONE         FIRST TITLE\n"
      "\n"
      "$MAIN INSEQ=2,7, EXSEQ=5 $\n"
      " ENGINE TWO\n"
      "  second title  \n");
  EXPECT_EQ(deck.runs[0].aircraft.name, "XENGINE ONE         FIRST TITLE");
  EXPECT_EQ(deck.runs[1].aircraft.name, "ENGINE TWO");
  EXPECT_EQ(deck.engine_id, "ENGINE TWO");
  EXPECT_EQ(deck.title1, "");
  EXPECT_EQ(deck.title2, "second title");
}

TEST(DeckSequence, CrLfAndCommentLines) {
  const Deck deck = read_deck(
      "* comment\r\n! comment\r\nC comment\r\n\r\n$MAIN NWT=1, WTL=1., NHF=1, HFL=0.,\r\n INSEQ=7, EXSEQ=5 $\r\n");
  ASSERT_EQ(deck.runs.size(), 1u);
  EXPECT_EQ(deck.runs[0].line, 5);
}

TEST(DeckMerge, LimitsComeFromTheLastRunOfEachKind) {
  const Deck deck = read_deck(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=3,7, EXSEQ=5,7 $\n"
      "$AERT1 ACLMD=1., ALPMX=2., GALMX=3., S=10. $\n"
      "$MAIN INSEQ=3,7, EXSEQ=6,7 $\n"
      "$AERT1 ACLMD=4., ALPMX=5., GALMX=6. $\n"
      "$MAIN INSEQ=3,7, EXSEQ=6 $\n"
      "$AERT1 ACLMD=7., S=20. $\n");
  const AircraftDefinition merged = milstol::deck::merged_aircraft(deck);
  EXPECT_EQ(merged.takeoff_limits, (milstol::AlphaLimits{1.0, 2.0, 3.0}));
  EXPECT_EQ(merged.landing_limits, (milstol::AlphaLimits{7.0, 5.0, 6.0}));
  EXPECT_EQ(merged.wing_area_ft2, 20.0);
  try {
    milstol::deck::merged_aircraft(Deck{});
    ADD_FAILURE() << "no error";
  } catch (const DeckError& e) {
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.message(), "the deck has no takeoff or landing run");
  }
}

// --------------------------------------------------------------- errors

TEST(DeckErrors, UnterminatedGroup) {
  expect_error("$MAIN NWT=1, WTL=1.,\n NHF=1, HFL=0.\n", 1, "namelist MAIN is not terminated ($ or &END missing)");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,7, EXSEQ=5\n$TAKEOF1 VSC=1. $\n", 2,
               "namelist MAIN from line 1 is not terminated before $TAKEOF1");
}

TEST(DeckErrors, UnknownVariable) {
  expect_error(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,7, EXSEQ=5 $\n"
      "$TAKEOF1 VSC=1.05,\n"
      "   FOO=3. $\n",
      3, "unknown variable FOO in namelist TAKEOF1");
  // A variable of another group is unknown here (HFOB is LAND1's).
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,7, EXSEQ=5 $\n$TAKEOF1 HFOB=50. $\n", 2,
               "unknown variable HFOB in namelist TAKEOF1");
}

TEST(DeckErrors, UnknownOrUnexpectedGroup) {
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,7, EXSEQ=5 $\n\n$TAKEOFF VSC=1. $\n", 3,
               "unknown namelist TAKEOFF");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,7, EXSEQ=5 $\n$LAND1 DFLP=50. $\n", 2,
               "expected namelist TAKEOF1, found namelist LAND1");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,7, EXSEQ=5 $\nVSC=1.05 $\n", 2,
               "expected namelist TAKEOF1, found 'VSC=1.05 $'");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=5,7, EXSEQ=5 $\n", 1,
               "expected namelist TAKEOF1, found the end of the deck");
  expect_error("", 1, "expected namelist MAIN, found the end of the deck");
}

TEST(DeckErrors, BadNumber) {
  expect_error("$MAIN NWT=1, WTL=1.2.3, NHF=1, HFL=0., INSEQ=7, EXSEQ=5 $\n", 1,
               "bad number 1.2.3 for WTL in namelist MAIN");
  expect_error("$MAIN NWT=1,\n WTL=12A, NHF=1, HFL=0., INSEQ=7, EXSEQ=5 $\n", 2,
               "bad number 12A for WTL in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=1.E, NHF=1 $\n", 1, "bad number 1.E for WTL in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=1E400, NHF=1 $\n", 1, "bad number 1E400 for WTL in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL='A', NHF=1 $\n", 1, "unexpected character ''' in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=, NHF=1 $\n", 1, "no value given for WTL in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=1.,,2. $\n", 1, "empty value in WTL (null values are not read) in namelist MAIN");
  expect_error("$MAIN NWT 1 $\n", 1, "expected = after NWT, found 1 in namelist MAIN");
  expect_error("$MAIN 5. $\n", 1, "expected a variable name, found 5. in namelist MAIN");
  expect_error("$MAIN NWT=1 $ NHF=1\n", 1, "text after the end of namelist MAIN");
  expect_error("$MAIN NWT=1 $2\n", 1, "text after the end of namelist MAIN");
}

TEST(DeckErrors, MissingTitleCard) {
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=2,5,7, EXSEQ=5 $\n GE ENGINE\n$TAKEOF1 VSC=1. $\n", 3,
               "missing title card 2: found namelist TAKEOF1");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=2,7, EXSEQ=5 $\n GE ENGINE\n", 2,
               "missing title card 2: the deck ends");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=2,7, EXSEQ=5 $", 1, "missing title card 1: the deck ends");
}

TEST(DeckErrors, InseqAndExseqEntries) {
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=1,7, EXSEQ=5 $\n", 1,
               "error in namelist MAIN, INSEQ or EXSEQ: INSEQ(1) = 1");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0.,\n INSEQ=3,9, EXSEQ=5 $\n$AERT1 S=1. $\n", 1,
               "error in namelist MAIN, INSEQ or EXSEQ: INSEQ(2) = 9");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5,4 $\n", 1,
               "error in namelist MAIN, INSEQ or EXSEQ: EXSEQ(2) = 4");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., EXSEQ=5 $\n", 1,
               "error in namelist MAIN, INSEQ or EXSEQ: INSEQ has no 7 to end the input");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=2.5 $\n", 1,
               "INSEQ must be an integer, found 2.5 in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=9*7 $\n", 1, "INSEQ has more than 8 values in namelist MAIN");
}

TEST(DeckErrors, TooFewTableValues) {
  expect_error(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=3,7, EXSEQ=5 $\n"
      "$AERT1 NX=2, NY=2, NZ=1, XC=0.,1., YC=0.,1., ZC=0.,\n"
      "  CLA=3*0., CDA=4*0. $\n",
      2, "namelist AERT1: CLA has 3 values, NX*NY*NZ needs 4");
  expect_error(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=3,7, EXSEQ=5 $\n"
      "$AERT1 NX=3, XC=0.,1. $\n",
      2, "namelist AERT1: XC has 2 values, NX needs 3");
  expect_error(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=4,7, EXSEQ=5 $\n"
      "$THT1 N=2, VKS=0.,1., THST=2*0., RDRG=2*0., TIDL=2*0., DWME=1. $\n",
      2, "namelist THT1: DWME has 1 values, N needs 2");
  expect_error("$MAIN NWT=2, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5 $\n", 1,
               "namelist MAIN: WTL has 1 values, NWT needs 2");
  expect_error("$MAIN WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5 $\n", 1,
               "namelist MAIN: NWT is not given (the number of weights)");
}

TEST(DeckErrors, ArrayPastItsCap) {
  expect_error(
      "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=3,7, EXSEQ=5 $\n"
      "$AERT1 CLA=9999*0.,\n 0.,\n 0. $\n",
      4, "CLA has more than 10000 values in namelist AERT1");
  expect_error("$MAIN NWT=1, WTL=11*1. $\n", 1, "WTL has more than 10 values in namelist MAIN");
  expect_error("$MAIN NWT=11 $\n", 1, "NWT must be from 1 to 10, found 11 in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=3,7 $\n$AERT1 NX=10001 $\n", 2,
               "NX must be from 0 to 10000, found 10001 in namelist AERT1");
  expect_error("$MAIN VWK=1.,2. $\n", 1, "VWK takes one value in namelist MAIN");
}

TEST(DeckErrors, RepeatCount) {
  expect_error("$MAIN NWT=1, WTL=0*1. $\n", 1, "bad repeat count 0* for WTL in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=2.*1. $\n", 1, "bad repeat count 2.* for WTL in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=-2*1. $\n", 1, "bad repeat count -2* for WTL in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=2* $\n", 1, "repeat count 2* of WTL has no value in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=99999999999999999999999*1. $\n", 1, "WTL has more than 10 values in namelist MAIN");
}

TEST(DeckErrors, SubscriptedAssignment) {
  expect_error("$MAIN NWT=1, WTL(0)=1. $\n", 1, "subscript 0 of WTL is not an integer from 1 to 10 in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL(11)=1. $\n", 1, "subscript 11 of WTL is not an integer from 1 to 10 in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL(1.5)=1. $\n", 1,
               "subscript 1.5 of WTL is not an integer from 1 to 10 in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL(10)=1.,2. $\n", 1, "WTL has more than 10 values in namelist MAIN");
  expect_error("$MAIN NWT(1)=1 $\n", 1, "NWT is not an array in namelist MAIN");
  expect_error("$MAIN WTL(2=1. $\n", 1, "expected ) after the subscript of WTL in namelist MAIN");
}

TEST(DeckErrors, RealForInteger) {
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=3,7 $\n$AERT1 NX=10.5 $\n", 2,
               "NX must be an integer, found 10.5 in namelist AERT1");
  expect_error("$MAIN IATM=6 $\n", 1, "IATM must be from 0 to 5, found 6 in namelist MAIN");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=3,7 $\n$AERT1 JFIG=0 $\n", 2,
               "JFIG must be from 1 to 3, found 0 in namelist AERT1");
  expect_error("$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=4,7 $\n$THT1 NENG=3. $\n", 2,
               "NENG must be from 0 to 2, found 3. in namelist THT1");
}

TEST(DeckErrors, LowerCaseNamesInMessagesAreUpperCase) {
  expect_error("$main nwt=1, wtl=1., nhf=1, hfl=0., inseq=5,7 $\n$takeof1 vsc=1., foo=2. $\n", 2,
               "unknown variable FOO in namelist TAKEOF1");
  expect_error("$main nwt=1, wtl=1., nhf=1, hfl=0., inseq=5,7 $\n$land1 dflp=1. $\n", 2,
               "expected namelist TAKEOF1, found namelist LAND1");
}

TEST(DeckErrors, DeckAndRunCaps) {
  const std::string long_deck = "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5 $\n" +
                                std::string(milstol::deck::max_deck_characters, '\n');
  EXPECT_THROW(read_deck(long_deck), DeckError);
  try {
    read_deck(long_deck);
  } catch (const DeckError& e) {
    EXPECT_EQ(e.message(), "the deck is longer than 1000000 characters");
  }

  std::string many = "$MAIN NWT=1, WTL=1., NHF=1, HFL=0., INSEQ=7, EXSEQ=5,5,5,5,5,5,5,7 $\n";
  for (int i = 0; i < 13; ++i) many += "$MAIN $\n";
  EXPECT_EQ(read_deck(many).runs.size(), 98u);  // 14 cases of 7 runs
  many += "$MAIN $\n";                          // the 101st run is in case 15, on line 15
  expect_error(many, 15, "the deck asks for more than 100 runs");
}

}  // namespace
