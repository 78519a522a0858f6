// The cilium's watchdog (cilium/study_watchdog.hpp): silent on the cilium at rest, and each
// limit, broken on one point of a hand-made state, stops it naming that point and the quantity.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "cilium/study_watchdog.hpp"

using namespace biofsi;

namespace {

cilium::CiliumChannel small_channel() {
  cilium::PhysicalParameters p;
  cilium::Resolution r;
  r.cells_per_length = 10;
  return cilium::CiliumChannel(p, r);
}

// The message check_cilium throws after `change` edits point 5 of the resting state ("" if none).
template <class Change>
std::string message_after(Change change) {
  cilium::CiliumChannel channel = small_channel();
  Eigen::Matrix3Xd x = channel.filament().positions(), u = channel.filament().velocities();
  change(x, u);
  channel.set_cilium(x, u);
  try {
    cilium::check_cilium(channel);
  } catch (const cilium::CiliumUnstable& e) {
    return e.what();
  }
  return "";
}

void expect_stop(const std::string& message, const std::string& fragment) {
  EXPECT_NE(message.find("cilium unstable at step 0"), std::string::npos) << message;
  EXPECT_NE(message.find("point 5: " + fragment), std::string::npos) << message;
  EXPECT_NE(message.find("flow.reynolds_peak"), std::string::npos) << message;  // the key to change
}

}  // namespace

TEST(CiliumWatchdog, SilentOnTheCiliumAtRest) {
  EXPECT_EQ(message_after([](Eigen::Matrix3Xd&, Eigen::Matrix3Xd&) {}), "");
}

TEST(CiliumWatchdog, RewordsAnInstabilityFoundInsideTheStep) {
  const cilium::CiliumChannel channel = small_channel();
  try {
    cilium::throw_unstable(channel, "point 5: velocity not finite");
  } catch (const cilium::CiliumUnstable& e) {
    expect_stop(e.what(), "velocity not finite");
  }
}

TEST(CiliumWatchdog, StopsAStretchedSegment) {
  // Points 5 and up lifted by 0.2 ds: segment 5 is 1.2 ds long, the others keep theirs.
  const std::string m = message_after([](Eigen::Matrix3Xd& x, Eigen::Matrix3Xd&) {
    const double ds = (x.col(1) - x.col(0)).norm();
    x.rightCols(x.cols() - 5).row(2).array() += 0.2 * ds;
  });
  expect_stop(m, "segment stretched by 0.2");
}

TEST(CiliumWatchdog, StopsAPointFasterThanHalfACellPerStep) {
  expect_stop(message_after([](Eigen::Matrix3Xd&, Eigen::Matrix3Xd& u) { u(0, 5) = 0.6; }), "moves 0.6 cells");
  EXPECT_EQ(message_after([](Eigen::Matrix3Xd&, Eigen::Matrix3Xd& u) { u(0, 5) = 0.4; }), "");
}

TEST(CiliumWatchdog, StopsAPointThroughTheBottomWall) {
  // The cilium straight but tilted 0.3 rad below the wall plane from its base: every segment
  // keeps its length, and the first point below z = -1/2 is the one named.
  int first_below = -1;
  const std::string m = message_after([&](Eigen::Matrix3Xd& x, Eigen::Matrix3Xd&) {
    const double ds = (x.col(1) - x.col(0)).norm();
    const Eigen::Vector3d direction(std::cos(0.3), 0.0, -std::sin(0.3));
    for (Eigen::Index i = 1; i < x.cols(); ++i) {
      x.col(i) = x.col(0) + double(i) * ds * direction;
      if (first_below < 0 && x(2, i) < -0.5) first_below = int(i);
    }
  });
  ASSERT_GT(first_below, 0);
  EXPECT_NE(m.find("point " + std::to_string(first_below) + ": through the bottom wall"), std::string::npos) << m;
}
