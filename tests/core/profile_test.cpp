// Quantization profiles: conversion between the paper's and finer steps, validation.

#include "code.h"
#include "profile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

namespace hc {
namespace {

PoseVector code(std::string_view text) {
    auto r = parseCode(text);
    EXPECT_TRUE(r.ok()) << text;
    return r.ok() ? *r : PoseVector{};
}

// Step ratio paper/fine of DOF d (an integer for the built-in pair).
int ratio(int d) {
    return static_cast<int>(std::lround(paperProfile().step[d] / fineProfile().step[d]));
}

TEST(Profile, BuiltInProfilesAreValidAndFindableByName) {
    EXPECT_TRUE(validateProfile(paperProfile()).ok());
    EXPECT_TRUE(validateProfile(fineProfile()).ok());
    EXPECT_EQ(builtinProfile("paper"), &paperProfile());
    EXPECT_EQ(builtinProfile("fine"), &fineProfile());
    EXPECT_EQ(builtinProfile("coarse"), nullptr);
}

TEST(Profile, PaperStepsAreTheSpecDefaults) {
    const Profile& p = paperProfile();
    EXPECT_EQ(p.step[dofIndex('a')], 10);
    EXPECT_EQ(p.step[dofIndex('d')], 5);
    EXPECT_EQ(p.step[dofIndex('u')], 20);
    EXPECT_EQ(p.step[dofIndex('y')], 10);
    EXPECT_EQ(toAngles(code("a4D2w"), p)[dofIndex('d')], -10);
}

TEST(Convert, PaperToFineIsExact) {
    // given the victory pose in paper steps
    const PoseVector v = code("a4b3c3DhLm4n9o6pq5r9s6Tu2x3");
    // when it is expressed in fine steps
    const auto r = convert(v, paperProfile(), fineProfile());
    // then every DOF converts exactly and keeps its angle
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r->exact());
    EXPECT_EQ(r->report, "");
    for (int d = 0; d < kDofCount; ++d)
        EXPECT_EQ(r->vector[d], v[d] * ratio(d)) << d;
    EXPECT_EQ(toAngles(r->vector, fineProfile()), toAngles(v, paperProfile()));
}

TEST(Convert, RoundTripsExactlyWhereStepsDivide) {
    std::mt19937 rng(42);
    std::uniform_int_distribution<int> value(-199, 199); // 199 * 5 stays within 999
    for (int round = 0; round < 200; ++round) {
        PoseVector v{};
        for (int& x : v)
            x = value(rng);
        const auto fine = convert(v, paperProfile(), fineProfile());
        ASSERT_TRUE(fine.ok());
        EXPECT_TRUE(fine->exact());
        const auto back = convert(fine->vector, fineProfile(), paperProfile());
        ASSERT_TRUE(back.ok());
        EXPECT_TRUE(back->exact()) << back->report;
        EXPECT_EQ(back->vector, v);
    }
}

TEST(Convert, FineToPaperIsExactForMultiples) {
    PoseVector fine{};
    fine[dofIndex('a')] = 5;  // 10 degrees
    fine[dofIndex('d')] = -5; // -5 degrees
    fine[dofIndex('u')] = 8;  // 40 degrees
    fine[dofIndex('z')] = 15; // 30 mm
    const auto r = convert(fine, fineProfile(), paperProfile());
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r->exact());
    EXPECT_EQ(compact(r->vector), "aDu2z3");
}

TEST(Convert, FineToPaperReportsRounding) {
    PoseVector fine{};
    fine[dofIndex('a')] = 3; // 6 degrees: 0.6 of a paper step
    fine[dofIndex('e')] = 5; // exact
    fine[dofIndex('h')] = 7; // 7 degrees: 1.4 paper steps
    const auto r = convert(fine, fineProfile(), paperProfile());
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(r->exact());
    EXPECT_EQ(r->rounded, (std::vector<int>{dofIndex('a'), dofIndex('h')}));
    EXPECT_EQ(r->vector[dofIndex('a')], 1);
    EXPECT_EQ(r->vector[dofIndex('e')], 1);
    EXPECT_EQ(r->vector[dofIndex('h')], 1);
    EXPECT_NE(r->report.find("a: 6 -> 10"), std::string::npos) << r->report;
    EXPECT_NE(r->report.find("h: 7 -> 5"), std::string::npos) << r->report;
}

TEST(Convert, OverflowIsAnError) {
    // 999 paper steps of 10 degrees need 4995 fine steps.
    const auto r = convert(code("a999"), paperProfile(), fineProfile());
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("'a'"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("4995"), std::string::npos) << r.error().message;
    EXPECT_TRUE(convert(code("a199"), paperProfile(), fineProfile()).ok());
    EXPECT_FALSE(convert(code("a200"), paperProfile(), fineProfile()).ok());
}

TEST(Convert, ToAUserProfileWithNonDividingSteps) {
    Profile p = paperProfile();
    p.name = "coarse-3";
    p.step.fill(30);
    ASSERT_TRUE(validateProfile(p).ok());
    const auto r = convert(code("a3e4"), paperProfile(), p);
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->vector[dofIndex('a')], 1); // 30 degrees: exact
    EXPECT_EQ(r->vector[dofIndex('e')], 1); // 40 degrees: rounded
    EXPECT_EQ(r->rounded, (std::vector<int>{dofIndex('e')}));
}

TEST(ValidateProfile, RejectsAMissingOrBadName) {
    Profile p = paperProfile();
    p.name = "";
    EXPECT_FALSE(validateProfile(p).ok());
    p.name = "my profile";
    EXPECT_FALSE(validateProfile(p).ok());
    p.name = "my_profile-2";
    EXPECT_TRUE(validateProfile(p).ok());
}

TEST(ValidateProfile, RejectsNonPositiveOrNonFiniteSteps) {
    for (double bad : {0.0, -5.0, 361.0, std::numeric_limits<double>::infinity(),
                       std::numeric_limits<double>::quiet_NaN()}) {
        Profile p = paperProfile();
        p.name = "user";
        p.step[dofIndex('k')] = bad;
        const Status s = validateProfile(p);
        ASSERT_FALSE(s.ok()) << bad;
        EXPECT_NE(s.error().message.find("'k'"), std::string::npos) << s.error().message;
    }
    Profile p = paperProfile();
    p.name = "user";
    p.step[dofIndex('k')] = 0.5;
    EXPECT_TRUE(validateProfile(p).ok());
}

} // namespace
} // namespace hc
