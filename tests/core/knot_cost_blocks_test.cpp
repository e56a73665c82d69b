// KnotCostBlocks: which form the sizes choose, which structure the compact form finds in L_ux
// and L_uu, and that every way of reading the blocks back gives exactly the numbers of the
// dense blocks they were stored from.
#include "core/knot_cost_blocks.hpp"

#include <gtest/gtest.h>

#include <random>

namespace jetddp {
namespace {

constexpr int NDX = 5, NU = 3;
using Full = CostDerivatives<6, NDX, NU>;
using Stored = KnotCostBlocks<6, NDX, NU, true>;

// Dense blocks with seeded random entries; L_ux zero and L_uu diagonal unless asked otherwise.
Full randomBlocks(unsigned seed, bool coupled, bool dense_uu) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> entry(-2.0, 2.0);
  const auto fill = [&](auto& m) {
    for (int j = 0; j < m.cols(); ++j)
      for (int i = 0; i < m.rows(); ++i) m(i, j) = entry(rng);
  };
  Full full;
  full.setZero();
  fill(full.Lx);
  fill(full.Lu);
  fill(full.Lxx);
  if (coupled) fill(full.Lux);
  if (dense_uu)
    fill(full.Luu);
  else
    for (int i = 0; i < NU; ++i) full.Luu(i, i) = entry(rng);
  return full;
}

// Each case: the structure found, and the read-backs against the dense blocks, bit for bit.
void expectReadBack(const Full& full, bool ux_zero, bool uu_diagonal) {
  Stored stored;
  stored.store(full);
  EXPECT_EQ(stored.uxZero(), ux_zero);
  EXPECT_EQ(stored.uuDiagonal(), uu_diagonal);
  EXPECT_TRUE(stored.Lx == full.Lx && stored.Lu == full.Lu && stored.Lxx == full.Lxx);
  EXPECT_TRUE(stored.lux() == full.Lux);
  EXPECT_TRUE(stored.luu() == full.Luu);

  Eigen::Matrix<double, NU, 2> uu_cols;
  stored.luuColumns<1, 2>(uu_cols);
  EXPECT_TRUE(uu_cols == full.Luu.middleCols<2>(1));
  Eigen::Matrix<double, NU, 3> ux_cols;
  stored.luxColumns<2, 3>(ux_cols);
  EXPECT_TRUE(ux_cols == full.Lux.middleCols<3>(2));

  // The sums the backward pass forms, L + A B, against the same sum of the dense blocks.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> entry(-1.0, 1.0);
  Eigen::Matrix<double, NU, 4> A;
  Eigen::Matrix<double, 4, NU> B_uu;
  Eigen::Matrix<double, 4, NDX> B_ux;
  for (double* p = A.data(); p != A.data() + A.size(); ++p) *p = entry(rng);
  for (double* p = B_uu.data(); p != B_uu.data() + B_uu.size(); ++p) *p = entry(rng);
  for (double* p = B_ux.data(); p != B_ux.data() + B_ux.size(); ++p) *p = entry(rng);
  Eigen::Matrix<double, NU, NU> quu;
  stored.assignLuuPlus(quu, A.lazyProduct(B_uu));
  const Eigen::Matrix<double, NU, NU> quu_dense = full.Luu + A.lazyProduct(B_uu);
  EXPECT_TRUE(quu == quu_dense) << quu - quu_dense;
  Eigen::Matrix<double, NU, NDX> qux;
  stored.assignLuxPlus(qux, A.lazyProduct(B_ux));
  const Eigen::Matrix<double, NU, NDX> qux_dense = full.Lux + A.lazyProduct(B_ux);
  EXPECT_TRUE(qux == qux_dense) << qux - qux_dense;
}

TEST(KnotCostBlocks, TheCompactFormIsChosenWhereLuxAndLuuOutweighLxx) {
  static_assert(kCompactCostBlocks<12, 18>);   // the satellite: 540 against 174 numbers
  static_assert(!kCompactCostBlocks<76, 38>);  // Valkyrie: 4294 against 5890
  static_assert(!kCompactCostBlocks<12, 4>);   // the quadrotor
  static_assert(!kCompactCostBlocks<4, 1>);    // the cart-pole
  static_assert(kCompactCostBlocks<2, 3> && !kCompactCostBlocks<3, 2>);  // 15 > 9, 10 < 14
  EXPECT_TRUE((KnotCostBlocks<13, 12, 18>::kCompact));
  EXPECT_FALSE((KnotCostBlocks<4, 4, 1>::kCompact));
}

TEST(KnotCostBlocks, AControlLossAloneIsStoredAsADiagonal) {
  for (unsigned seed = 1; seed <= 5; ++seed)
    expectReadBack(randomBlocks(seed, false, false), true, true);
}

TEST(KnotCostBlocks, CoupledOrDenseBlocksAreStoredWhole) {
  for (unsigned seed = 11; seed <= 15; ++seed) {
    expectReadBack(randomBlocks(seed, true, false), false, true);
    expectReadBack(randomBlocks(seed, false, true), true, false);
    expectReadBack(randomBlocks(seed, true, true), false, false);
  }
}

TEST(KnotCostBlocks, OneNonzeroEntryIsEnoughToStoreTheBlock) {
  Full full = randomBlocks(3, false, false);
  full.Lux(NU - 1, NDX - 1) = 1e-300;  // the last entry: the whole block must be scanned
  full.Luu(0, NU - 1) = -1e-300;
  expectReadBack(full, false, false);
}

TEST(KnotCostBlocks, AStructureChangeBetweenStoresIsFollowed) {
  // A knot's blocks are stored anew every iteration: dense, then diagonal, then dense again.
  Stored stored;
  const Full dense = randomBlocks(21, true, true), diagonal = randomBlocks(22, false, false);
  stored.store(dense);
  stored.store(diagonal);
  EXPECT_TRUE(stored.uxZero() && stored.uuDiagonal());
  EXPECT_TRUE(stored.luu() == diagonal.Luu && stored.lux() == diagonal.Lux);
  stored.store(dense);
  EXPECT_FALSE(stored.uxZero() || stored.uuDiagonal());
  EXPECT_TRUE(stored.luu() == dense.Luu && stored.lux() == dense.Lux);
}

TEST(KnotCostBlocks, TheDenseFormReadsItsBlocksAsStored) {
  KnotCostBlocks<6, NDX, NU, false> dense;
  static_cast<Full&>(dense) = randomBlocks(31, true, true);
  const Full& full = dense;
  EXPECT_FALSE(dense.uxZero() || dense.uuDiagonal());
  EXPECT_TRUE(dense.lux() == full.Lux && dense.luu() == full.Luu);
  Eigen::Matrix<double, NU, 2> uu_cols;
  dense.luuColumns<1, 2>(uu_cols);
  EXPECT_TRUE(uu_cols == full.Luu.middleCols<2>(1));
  const Eigen::Matrix<double, NU, NU> p = Eigen::Matrix<double, NU, NU>::Constant(0.25);
  Eigen::Matrix<double, NU, NU> quu;
  dense.assignLuuPlus(quu, p);
  EXPECT_TRUE(quu == full.Luu + p);
}

}  // namespace
}  // namespace jetddp
