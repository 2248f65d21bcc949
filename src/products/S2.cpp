// S2: G'' against omega, from the inputs, plan and tables of S1 (figures/S2.gp plots the loss).
// S1's groups feed the report; S2's, the same artifacts, feed nothing twice.
#include "products/ProductSpec.h"

namespace fj::products {

const ProductSpec& s1_product();

const ProductSpec& s2_product() {
  static const ProductSpec spec = [] {
    ProductSpec s = s1_product();
    s.name = "S2";
    s.description = "G'' against omega at one mu and gamma0, per phi - phi_c (S1's tables)";
    s.keys.clear();  // S1 owns figures.S1.*
    s.report_sections.clear();
    s.report_params.clear();
    return s;
  }();
  return spec;
}

}  // namespace fj::products
