#include <sulcus/base/input_error.h>
#include <sulcus/model/manufactured_solution.h>
#include <sulcus/physics/neo_hookean_growth.h>

#include <iostream>
#include <map>
#include <sstream>

namespace sulcus
{
  namespace
  {
    constexpr double delta = 1e-3;

    /** Fourth-order central difference of f along e at p. */
    template <int dim, typename T, typename F>
    T
    derivative(const F &f, const Point<dim> &p, const unsigned int e)
    {
      Point<dim> a = p, b = p, c = p, d = p;
      a[e] += 2. * delta;
      b[e] += delta;
      c[e] -= delta;
      d[e] -= 2. * delta;
      return (-f(a) + 8. * f(b) - 8. * f(c) + f(d)) / (12. * delta);
    }
  } // namespace



  template <int dim>
  ManufacturedSolution<dim>::ManufacturedSolution()
      : Function<dim>(dim)
  {
  }



  template <int dim>
  void
  ManufacturedSolution<dim>::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Manufactured solution");
    prm.declare_entry("Enable",
                      "false",
                      Patterns::Bool(),
                      "Solve for a given displacement (verification): the "
                      "body force and the boundary data are made from it. "
                      "Needs Scene/Type = box and uniform growth.");
    prm.declare_entry("Displacement",
                      "0.1*sin(pi*x)*y*t; 0.05*x*x*y*t",
                      Patterns::Anything(),
                      "u*(x,y[,z],t), one expression per component, "
                      "separated by ';'.");
    prm.leave_subsection();
  }



  template <int dim>
  void
  ManufacturedSolution<dim>::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Manufactured solution");
    enabled                = prm.get_bool("Enable");
    const std::string text = prm.get("Displacement");
    prm.leave_subsection();
    if (!enabled)
      return;
    const auto parts = Utilities::split_string_list(text, ';');
    if (parts.size() != dim)
      throw InputError("Manufactured solution/Displacement",
                       std::to_string(parts.size())
                         + " components given, the dimension needs "
                         + std::to_string(dim));
    u = std::make_shared<FunctionParser<dim>>(dim);
    std::ostringstream    muparser_text;
    std::streambuf *const cerr_buffer = std::cerr.rdbuf(muparser_text.rdbuf());
    try
    {
      u->initialize(dim == 2 ? "x,y,t" : "x,y,z,t",
                    parts,
                    std::map<std::string, double>{{"pi", M_PI}},
                    true);
      u->value(Point<dim>(), 0);
    }
    catch (const ExceptionBase &e)
    {
      std::cerr.rdbuf(cerr_buffer);
      throw InputError("Manufactured solution/Displacement",
                       "cannot parse the expressions '" + text + "'");
    }
    std::cerr.rdbuf(cerr_buffer);
  }



  template <int dim>
  void
  ManufacturedSolution<dim>::set_time(const double t)
  {
    Function<dim>::set_time(t);
    if (u)
      u->set_time(t);
  }



  template <int dim>
  double
  ManufacturedSolution<dim>::value(const Point<dim>  &p,
                                   const unsigned int component) const
  {
    return u->value(p, component);
  }



  template <int dim>
  Tensor<1, dim>
  ManufacturedSolution<dim>::gradient(const Point<dim>  &p,
                                      const unsigned int component) const
  {
    Tensor<1, dim> g;
    for (unsigned int e = 0; e < dim; ++e)
      g[e] = derivative<dim, double>([&](const Point<dim> &x)
                                     { return u->value(x, component); },
                                     p,
                                     e);
    return g;
  }



  template <int dim>
  Tensor<2, dim>
  ManufacturedSolution<dim>::displacement_gradient(const Point<dim> &p) const
  {
    Tensor<2, dim> H;
    for (unsigned int c = 0; c < dim; ++c)
      H[c] = gradient(p, c);
    return H;
  }



  template <int dim>
  Tensor<1, dim>
  ManufacturedSolution<dim>::body_force(const Point<dim>        &p,
                                        const GrowthTensor<dim> &G,
                                        const double             mu,
                                        const double             kappa) const
  {
    const auto stress = [&](const Point<dim> &x)
    {
      const Tensor<2, dim>  F = deformation_gradient(displacement_gradient(x));
      MaterialResponse<dim> r;
      AssertThrow(NeoHookeanGrowth<dim>::evaluate(F, G, mu, kappa, false, r),
                  ExcMessage("the manufactured solution inverts the body"));
      return r.P;
    };
    Tensor<1, dim> b;
    for (unsigned int J = 0; J < dim; ++J)
    {
      const Tensor<2, dim> dP = derivative<dim, Tensor<2, dim>>(stress, p, J);
      for (unsigned int i = 0; i < dim; ++i)
        b[i] -= dP[i][J];
    }
    return b;
  }



  template class ManufacturedSolution<2>;
  template class ManufacturedSolution<3>;
} // namespace sulcus
