// Floppy modes of real packings: the fast certificate (LDL^T of C^T C) and the rank-revealing QR
// must give the same counts, below, near and above jamming; and the counts obey Maxwell's
// relation floppy - self-stresses = dofs - 2 - constraints.

#include <gtest/gtest.h>

#include <cstdio>

#include "LinearTestStates.h"
#include "linear/FloppyModes.h"

namespace fj::linear {
namespace {

TEST(FloppyModes, CertificateAndQrAgreeFromUnjammedToJammed) {
  std::size_t unjammed = 0, jammed = 0;
  for (double mu : {0.0, 0.1})
    for (double phi : {0.80, 0.83, 0.84, 0.85, 0.88}) {
      const dem::SystemState s = testing::sheared_packing(200, phi, mu, 7);
      const ContactNetwork net = contact_network(s, testing::law_with(mu));
      const FloppyCount fast = floppy_modes(net), qr = floppy_modes_by_qr(net);
      std::printf("mu = %g, phi = %.2f: %zu kept disks, %zu floppy modes, %zu self-stresses, "
                  "shear floppy %d (residual %.2g)\n",
                  mu, phi, net.kept.size(), qr.floppy_modes, qr.self_stresses, qr.shear_floppy,
                  qr.shear_residual);
      EXPECT_EQ(fast.floppy_modes, qr.floppy_modes) << "mu = " << mu << ", phi = " << phi;
      EXPECT_EQ(fast.self_stresses, qr.self_stresses) << "mu = " << mu << ", phi = " << phi;
      EXPECT_EQ(fast.shear_floppy, qr.shear_floppy) << "mu = " << mu << ", phi = " << phi;
      if (net.kept.size() >= 2) {
        EXPECT_EQ(static_cast<long>(qr.floppy_modes) - static_cast<long>(qr.self_stresses),
                  static_cast<long>(qr.dofs) - 2 - static_cast<long>(qr.constraints));
      }
      (qr.shear_floppy ? unjammed : jammed) += 1;
    }
  EXPECT_GT(unjammed, 0u) << "the unjammed side is exercised";
  EXPECT_GT(jammed, 0u) << "the jammed side is exercised";
}

}  // namespace
}  // namespace fj::linear
