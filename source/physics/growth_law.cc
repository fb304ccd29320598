#include <deal.II/base/quadrature_lib.h>

#include <sulcus/base/input_error.h>
#include <sulcus/physics/growth_law.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

namespace sulcus
{
  template <int dim>
  void
  GrowthLaw<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Growth");
    prm.declare_entry(
      "Schedule",
      "rate",
      Patterns::Selection("rate|ratio"),
      "How the tangential stretch s of G = sI + (1-s)N⊗N grows. 'ratio': "
      "the paper's Eq. 7, s = sqrt(g), g = g_w + σ (g_g(t) - g_w). 'rate': "
      "s = exp(∫ α σ(d/h(τ)) dτ) as in the codes behind the paper's "
      "figures. See doc/theory.md for the mapping between them.");
    prm.declare_entry("Direction",
                      "tangential",
                      Patterns::Selection("tangential|isotropic"),
                      "tangential: G = sI + (1-s)N⊗N, the paper's model. "
                      "isotropic: G = sI, for verification (free homogeneous "
                      "growth is stress free).");
    prm.declare_entry("Gray matter growth ratio",
                      "1 + 0.8*t",
                      Patterns::Anything(),
                      "g_g(t) for the 'ratio' schedule, an expression of t.");
    prm.declare_entry("White matter growth ratio",
                      "1",
                      Patterns::Anything(),
                      "g_w(t) for the 'ratio' schedule, an expression of t.");
    prm.declare_entry("Gray matter growth rate",
                      "1.9",
                      Patterns::Double(0.),
                      "α_g for the 'rate' schedule (per unit t).");
    prm.declare_entry("White matter growth rate",
                      "0",
                      Patterns::Double(0.),
                      "α_w for the 'rate' schedule (per unit t).");
    prm.declare_entry("Growth mask",
                      "1",
                      Patterns::Anything(),
                      "m(x,y[,z]) in [0,1] that scales the cortical growth "
                      "(0 = a region that does not grow). Values are clipped "
                      "to [0,1].");
    prm.declare_entry("Growth mask data",
                      "",
                      Patterns::Anything(),
                      "A file of values at the vertices of the imported "
                      "brain's surface file (Scene/Mesh/File), e.g. a label "
                      "of 0 (does not grow) and 1: a FreeSurfer curv file or "
                      "GIfTI. Each material point takes the value at the "
                      "input vertex nearest to its closest point on the outer "
                      "surface (the cortical column it belongs to), clipped "
                      "to [0,1], times Growth mask. Empty: none. $NAME and "
                      "${NAME} are replaced by environment variables.");
    prm.declare_entry("Growth mask field",
                      "",
                      Patterns::Anything(),
                      "The field of Growth mask data to use (a GIfTI "
                      "DataArray's Name); empty: the file's only field.");
    prm.declare_entry("Time quadrature intervals",
                      "20",
                      Patterns::Integer(1, 10000),
                      "Gauss intervals per unit t for the time integral of "
                      "the 'rate' schedule.");
    prm.leave_subsection();

    prm.enter_subsection("Perturbation");
    prm.declare_entry("Amplitude",
                      "0.01",
                      Patterns::Double(0., 1.),
                      "ε: the growth part s-1 is scaled by 1 + ε ξ(X), with "
                      "ξ a seeded sum of plane waves of unit RMS. It depends "
                      "on position only, so results do not depend on the "
                      "number of MPI ranks.");
    prm.declare_entry("Seed",
                      "1",
                      Patterns::Integer(0),
                      "Seed of the plane waves' directions, wavenumbers and "
                      "phases.");
    prm.declare_entry("Number of modes",
                      "32",
                      Patterns::Integer(0, 100000),
                      "Number of plane waves in ξ.");
    prm.declare_entry("Minimum wavenumber",
                      "5",
                      Patterns::Double(0.),
                      "Smallest |k| of the plane waves (radians per unit "
                      "length).");
    prm.declare_entry("Maximum wavenumber",
                      "60",
                      Patterns::Double(0.),
                      "Largest |k| of the plane waves.");
    prm.leave_subsection();
  }



  template <int dim>
  void
  GrowthLaw<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Growth");
    schedule
      = prm.get("Schedule") == "ratio" ? Schedule::ratio : Schedule::rate;
    isotropic = prm.get("Direction") == "isotropic";
    gray_ratio.initialize(prm.get("Gray matter growth ratio"),
                          "Growth/Gray matter growth ratio");
    white_ratio.initialize(prm.get("White matter growth ratio"),
                           "Growth/White matter growth ratio");
    alpha_gray  = prm.get_double("Gray matter growth rate");
    alpha_white = prm.get_double("White matter growth rate");
    mask_function.initialize(prm.get("Growth mask"), "Growth/Growth mask");
    mask_is_one   = (prm.get("Growth mask") == "1");
    mask_data     = prm.get("Growth mask data").empty()
                      ? std::string()
                      : expand_variables(prm.get("Growth mask data"),
                                     "Growth/Growth mask data");
    mask_field    = prm.get("Growth mask field");
    tau_intervals = prm.get_integer("Time quadrature intervals");
    prm.leave_subsection();

    if (schedule == Schedule::ratio)
      for (unsigned int i = 0; i <= 100; ++i)
      {
        const double t = i / 100.;
        for (const auto *e : {&gray_ratio, &white_ratio})
          if (!((*e)(t) > 0.) || !std::isfinite((*e)(t)))
          {
            std::ostringstream s;
            s << "the growth ratio must be positive for t in [0, 1], but "
                 "it is "
              << (*e)(t) << " at t = " << t;
            throw InputError(e->path(), s.str());
          }
      }

    prm.enter_subsection("Perturbation");
    amplitude                = prm.get_double("Amplitude");
    const unsigned int seed  = prm.get_integer("Seed");
    const unsigned int modes = prm.get_integer("Number of modes");
    const double       kmin  = prm.get_double("Minimum wavenumber");
    const double       kmax  = prm.get_double("Maximum wavenumber");
    prm.leave_subsection();
    if (kmax < kmin)
      throw InputError("Perturbation/Maximum wavenumber",
                       "the maximum wavenumber is smaller than the minimum");

    // std::mt19937's output sequence is fixed by the standard (unlike the
    // distributions), so the perturbation is the same on every platform.
    std::mt19937 rng(seed);
    const auto   uniform = [&rng]() { return rng() / 4294967296.0; };
    wave_vectors.resize(modes);
    phases.resize(modes);
    for (unsigned int m = 0; m < modes; ++m)
    {
      Tensor<1, dim> n;
      if (dim == 2)
      {
        const double a = 2. * M_PI * uniform();
        n[0]           = std::cos(a);
        n[1]           = std::sin(a);
      }
      else
      {
        const double z = 2. * uniform() - 1.;
        const double a = 2. * M_PI * uniform();
        const double r = std::sqrt(1. - z * z);
        n[0]           = r * std::cos(a);
        n[1]           = r * std::sin(a);
        n[dim - 1]     = z;
      }
      wave_vectors[m] = (kmin + (kmax - kmin) * uniform()) * n;
      phases[m]       = 2. * M_PI * uniform();
    }
  }



  template <int dim>
  void
  GrowthLaw<dim>::set_time(const double t, const CorticalProfile &p)
  {
    profile         = &p;
    t_now           = t;
    h_now           = p.thickness(t);
    gray_ratio_now  = gray_ratio(t);
    white_ratio_now = white_ratio(t);
    tau_weights.clear();
    tau_thickness.clear();
    if (schedule == Schedule::rate && t > 0.)
    {
      const unsigned int n
        = std::max(1u, static_cast<unsigned int>(std::ceil(t * tau_intervals)));
      const QGauss<1> gauss(4);
      for (unsigned int i = 0; i < n; ++i)
        for (unsigned int q = 0; q < gauss.size(); ++q)
        {
          const double tau = t * (i + gauss.point(q)[0]) / n;
          tau_weights.push_back(t * gauss.weight(q) / n);
          tau_thickness.push_back(p.thickness(tau));
        }
    }
  }



  template <int dim>
  double
  GrowthLaw<dim>::stretch(const GrowthPoint<dim> &p) const
  {
    double s = 1.;
    if (schedule == Schedule::ratio)
    {
      const double sigma = profile->cortex_weight(p.distance, h_now);
      const double g
        = white_ratio_now + p.mask * sigma * (gray_ratio_now - white_ratio_now);
      s = std::sqrt(g);
    }
    else
    {
      double integral = alpha_white * t_now;
      for (unsigned int i = 0; i < tau_weights.size(); ++i)
        integral += tau_weights[i] * p.mask * (alpha_gray - alpha_white)
                    * profile->cortex_weight(p.distance, tau_thickness[i]);
      s = std::exp(integral);
    }
    return 1. + (s - 1.) * (1. + amplitude * p.noise);
  }



  template <int dim>
  GrowthTensor<dim>
  GrowthLaw<dim>::growth_tensor(const GrowthPoint<dim> &p) const
  {
    GrowthTensor<dim> G;
    G.stretch   = stretch(p);
    G.normal    = p.normal;
    G.isotropic = isotropic;
    return G;
  }



  template <int dim>
  bool
  GrowthLaw<dim>::is_isotropic() const
  {
    return isotropic;
  }



  template <int dim>
  double
  GrowthLaw<dim>::mask(const Point<dim> &X) const
  {
    if (mask_is_one)
      return 1.;
    return std::clamp(mask_function.value(X), 0., 1.);
  }



  template <int dim>
  double
  GrowthLaw<dim>::noise(const Point<dim> &X) const
  {
    if (wave_vectors.empty())
      return 0.;
    double sum = 0.;
    for (unsigned int m = 0; m < wave_vectors.size(); ++m)
      sum += std::cos(wave_vectors[m] * X + phases[m]);
    // Unit root-mean-square amplitude for any number of modes.
    return sum * std::sqrt(2. / wave_vectors.size());
  }



  template <int dim>
  double
  GrowthLaw<dim>::current_thickness() const
  {
    return h_now;
  }



  template class GrowthLaw<2>;
  template class GrowthLaw<3>;
} // namespace sulcus
