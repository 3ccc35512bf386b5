// The pose and affine messages against their core structs: every field lands
// where the wire layout says (matrices row-major, A[row][col]), and a round
// trip gives back the struct bit for bit.
#include <gtest/gtest.h>

#include "bridge/conversions.hpp"

namespace swarm::bridge {
namespace {

// Distinct values, so that a swapped or transposed element shows.
Eigen::Matrix3d numbered(double base) {
  Eigen::Matrix3d M;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) M(r, c) = base + 10.0 * r + c + 0.125;
  return M;
}

autonomy::AffineMessage someAffine() {
  autonomy::AffineMessage a;
  a.utime = 1'234'567;
  a.tick = 89;
  a.seq = 90;
  a.source_id = 3;
  a.dimension = 3;
  a.s.A = numbered(0.0);
  a.s.A_dot = numbered(100.0);
  a.s.A_ddot = numbered(200.0);
  a.s.b = Eigen::Vector3d(1.5, -2.25, 3.0);
  a.s.b_dot = Eigen::Vector3d(-0.5, 0.75, 1e-9);
  a.s.b_ddot = Eigen::Vector3d(7.0, -8.0, 9.5);
  return a;
}

// utime, tick and seq, alike in every sequenced message and its struct.
template <typename A, typename B>
void expectSameStamp(const A& a, const B& b) {
  EXPECT_EQ(a.utime, b.utime);
  EXPECT_EQ(a.tick, b.tick);
  EXPECT_EQ(a.seq, b.seq);
}

TEST(AffineConversion, MatricesGoOnTheWireRowMajor) {
  const autonomy::AffineMessage a = someAffine();
  const swarmmsg::affine_t m = toAffineMsg(a);
  expectSameStamp(m, a);
  EXPECT_EQ(m.source_id, a.source_id);
  EXPECT_EQ(m.dimension, a.dimension);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(m.A[r][c], a.s.A(r, c));
      EXPECT_EQ(m.A_dot[r][c], a.s.A_dot(r, c));
      EXPECT_EQ(m.A_ddot[r][c], a.s.A_ddot(r, c));
    }
    EXPECT_EQ(m.b[r], a.s.b[r]);
    EXPECT_EQ(m.b_dot[r], a.s.b_dot[r]);
    EXPECT_EQ(m.b_ddot[r], a.s.b_ddot[r]);
  }
}

TEST(AffineConversion, RoundTripIsExact) {
  const autonomy::AffineMessage a = someAffine();
  const autonomy::AffineMessage back = fromAffineMsg(toAffineMsg(a));
  expectSameStamp(back, a);
  EXPECT_EQ(back.source_id, a.source_id);
  EXPECT_EQ(back.dimension, a.dimension);
  EXPECT_EQ(back.s.A, a.s.A);
  EXPECT_EQ(back.s.A_dot, a.s.A_dot);
  EXPECT_EQ(back.s.A_ddot, a.s.A_ddot);
  EXPECT_EQ(back.s.b, a.s.b);
  EXPECT_EQ(back.s.b_dot, a.s.b_dot);
  EXPECT_EQ(back.s.b_ddot, a.s.b_ddot);
}

TEST(PoseConversion, RoundTripIsExact) {
  autonomy::PoseMessage p;
  p.utime = 5'000'001;
  p.tick = 500;
  p.seq = 501;
  p.agent_id = 6;
  p.role = swarmmsg::agent_pose_t::ROLE_FOLLOWER;
  p.flags = swarmmsg::agent_pose_t::FLAG_AIRBORNE | swarmmsg::agent_pose_t::FLAG_AVOIDING;
  p.p_W = Eigen::Vector3d(1.0, 2.0, 3.0);
  p.v_W = Eigen::Vector3d(-0.1, 0.2, -0.3);
  p.v_cmd_W = Eigen::Vector3d(0.4, -0.5, 0.6);
  p.a_W = Eigen::Vector3d(7e-3, 8e-3, -9e-3);
  const swarmmsg::agent_pose_t m = toPoseMsg(p);
  expectSameStamp(m, p);
  EXPECT_EQ(m.p_W[2], p.p_W.z());
  const autonomy::PoseMessage back = fromPoseMsg(m);
  expectSameStamp(back, p);
  EXPECT_EQ(back.agent_id, p.agent_id);
  EXPECT_EQ(back.role, p.role);
  EXPECT_EQ(back.flags, p.flags);
  EXPECT_EQ(back.p_W, p.p_W);
  EXPECT_EQ(back.v_W, p.v_W);
  EXPECT_EQ(back.v_cmd_W, p.v_cmd_W);
  EXPECT_EQ(back.a_W, p.a_W);
}

}  // namespace
}  // namespace swarm::bridge
