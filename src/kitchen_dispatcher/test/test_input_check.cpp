#include "kitchen_dispatcher/input_check.h"

#include <gtest/gtest.h>

#include <limits>

using kitchen_dispatcher::frameProblem;
using kitchen_dispatcher::ObjectObservation;
using kitchen_dispatcher::observationProblem;

namespace
{
const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

ObjectObservation mug()
{
  ObjectObservation mug;
  mug.label = "mug";
  mug.centre = Eigen::Vector3d(0.1, 0.2, 0.9);
  mug.dimensions = Eigen::Vector3d(0.08, 0.08, 0.1);
  return mug;
}
}  // namespace

TEST(InputCheck, FrameWithinTheLimitIsFused)
{
  EXPECT_EQ(frameProblem(0, 100), "");
  EXPECT_EQ(frameProblem(100, 100), "");
}

TEST(InputCheck, FrameOverTheLimitNamesCountAndLimit)
{
  EXPECT_EQ(frameProblem(5000, 100), "5000 objects, more than the limit of 100 (~max_objects)");
}

TEST(InputCheck, ValidObservationHasNoProblem)
{
  EXPECT_EQ(observationProblem(mug()), "");
}

TEST(InputCheck, UnnormalisedQuaternionIsARotation)
{
  ObjectObservation object = mug();
  object.orientation = Eigen::Quaterniond(2.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(observationProblem(object), "");
}

/// The problem named for the mug with `change` applied to it.
template <class Change>
std::string problemOfMug(Change change)
{
  ObjectObservation object = mug();
  change(object);
  return observationProblem(object);
}

TEST(InputCheck, NonFinitePositionIsNamed)
{
  EXPECT_EQ(problemOfMug([](ObjectObservation& o) { o.centre.y() = kNaN; }), "its position is not finite");
  EXPECT_EQ(problemOfMug([](ObjectObservation& o) { o.centre.y() = kInf; }), "its position is not finite");
}

TEST(InputCheck, NonFiniteOrZeroOrientationIsNamed)
{
  EXPECT_EQ(problemOfMug([](ObjectObservation& o) { o.orientation = Eigen::Quaterniond(kNaN, 0.0, 0.0, 0.0); }),
            "its orientation is not finite");
  EXPECT_EQ(problemOfMug([](ObjectObservation& o) { o.orientation = Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0); }),
            "its orientation quaternion is zero");
}

TEST(InputCheck, NonFiniteOrNegativeDimensionsAreNamed)
{
  EXPECT_EQ(problemOfMug([](ObjectObservation& o) { o.dimensions.z() = kInf; }), "its dimensions are not finite");
  EXPECT_EQ(problemOfMug([](ObjectObservation& o) { o.dimensions.z() = -0.1; }), "its dimensions are negative");
}
