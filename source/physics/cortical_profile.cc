#include <sulcus/base/input_error.h>
#include <sulcus/physics/cortical_profile.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace sulcus
{
  void
  CorticalProfile::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    prm.declare_entry("Gray matter shear modulus",
                      "1",
                      Patterns::Double(0.),
                      "Shear modulus μ_g of the cortex. Only ratios of moduli "
                      "matter for the shape; energies scale with it.");
    prm.declare_entry("White matter shear modulus",
                      "1",
                      Patterns::Double(0.),
                      "Shear modulus μ_w of the core. The paper uses a "
                      "stiffness ratio μ_g/μ_w = 1.");
    prm.declare_entry("Bulk to shear modulus ratio",
                      "5",
                      Patterns::Double(0.),
                      "K/μ. The paper uses 5 (a compressible solid, "
                      "Poisson ratio 0.41).");
    prm.leave_subsection();

    prm.enter_subsection("Cortex");
    prm.declare_entry("Thickness",
                      "0.05 - 0.03*t",
                      Patterns::Anything(),
                      "Cortical thickness h(t) for t in [0, 1], an expression "
                      "of t in the units of the mesh (Table 2: 0.05-0.03*t "
                      "human, 0.1-0.005*t ferret, 0.1-0.05*t macaque).");
    prm.declare_entry("Profile sharpness",
                      "10",
                      Patterns::Double(0.),
                      "β in σ = 1/(1+exp(β(d/h-1))); the paper uses 10.");
    prm.leave_subsection();
  }



  void
  CorticalProfile::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Material");
    mu_gray    = prm.get_double("Gray matter shear modulus");
    mu_white   = prm.get_double("White matter shear modulus");
    bulk_ratio = prm.get_double("Bulk to shear modulus ratio");
    prm.leave_subsection();
    if (!(mu_gray > 0.))
      throw InputError("Material/Gray matter shear modulus",
                       "the shear modulus must be positive");
    if (!(mu_white > 0.))
      throw InputError("Material/White matter shear modulus",
                       "the shear modulus must be positive");
    if (!(bulk_ratio > 2. / 3.))
      throw InputError("Material/Bulk to shear modulus ratio",
                       "K/μ must exceed 2/3 (a positive Poisson ratio "
                       "bound; the paper uses 5)");

    prm.enter_subsection("Cortex");
    h.initialize(prm.get("Thickness"), "Cortex/Thickness");
    sharpness = prm.get_double("Profile sharpness");
    prm.leave_subsection();
    if (!(sharpness > 0.))
      throw InputError("Cortex/Profile sharpness", "β must be positive");
    for (unsigned int i = 0; i <= 100; ++i)
    {
      const double t = i / 100.;
      const double v = h(t);
      if (!(v > 0.) || !std::isfinite(v))
      {
        std::ostringstream s;
        s << "the thickness must be positive for t in [0, 1], but h(" << t
          << ") = " << v;
        throw InputError("Cortex/Thickness", s.str());
      }
    }
  }



  double
  CorticalProfile::thickness(const double t) const
  {
    return h(t);
  }



  double
  CorticalProfile::cortex_weight(const double d, const double h_now) const
  {
    // Clip the exponent so that deep points give exactly 0 and no overflow.
    const double x = std::min(sharpness * (d / h_now - 1.), 700.);
    return 1. / (1. + std::exp(x));
  }



  double
  CorticalProfile::shear_modulus(const double d, const double h_now) const
  {
    return mu_white + (mu_gray - mu_white) * cortex_weight(d, h_now);
  }



  double
  CorticalProfile::bulk_modulus(const double d, const double h_now) const
  {
    return bulk_ratio * shear_modulus(d, h_now);
  }
} // namespace sulcus
