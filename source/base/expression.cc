#include <deal.II/base/exceptions.h>

#include <sulcus/base/expression.h>
#include <sulcus/base/input_error.h>

#include <cmath>
#include <iostream>
#include <map>
#include <sstream>

namespace sulcus
{
  namespace
  {
    std::string
    variables(const int dim)
    {
      return dim == 1 ? "t" : (dim == 2 ? "x,y" : "x,y,z");
    }
  } // namespace



  template <int dim>
  void
  Expression<dim>::initialize(const std::string &text,
                              const std::string &entry_path)
  {
    expression = text;
    entry      = entry_path;
    auto   fp  = std::make_shared<FunctionParser<dim>>(1);
    double v   = 0.;
    // deal.II's FunctionParser prints muparser's complaint to std::cerr
    // before it throws; keep it, so that the user sees one line from us.
    std::ostringstream    muparser_text;
    std::streambuf *const cerr_buffer = std::cerr.rdbuf(muparser_text.rdbuf());
    try
    {
      fp->initialize(variables(dim),
                     text,
                     std::map<std::string, double>{{"pi", M_PI}});
      v = fp->value(Point<dim>());
    }
    catch (const ExceptionBase &e)
    {
      std::cerr.rdbuf(cerr_buffer);
      std::ostringstream info;
      e.print_info(info);
      std::string msg = info.str();
      // Keep the first line of muparser's explanation.
      const auto nl = msg.find_first_not_of("\n ");
      msg           = msg.substr(nl == std::string::npos ? 0 : nl);
      for (auto &c : msg)
        if (c == '\n')
          c = ' ';
      throw InputError(entry_path,
                       "cannot parse the expression '" + text
                         + "' (variables: " + variables(dim) + "): " + msg);
    }
    std::cerr.rdbuf(cerr_buffer);
    // Copies share the (immutable) parser.
    parser = fp;
    if (!std::isfinite(v))
      throw InputError(entry_path,
                       "the expression '" + text
                         + "' is not finite at the origin");
  }



  template <int dim>
  double
  Expression<dim>::value(const Point<dim> &p) const
  {
    return parser->value(p);
  }



  template <int dim>
  double
  Expression<dim>::operator()(const double t) const
  {
    static_assert(dim >= 1, "");
    Point<dim> p;
    p[0] = t;
    return parser->value(p);
  }



  template <int dim>
  const std::string &
  Expression<dim>::text() const
  {
    return expression;
  }



  template <int dim>
  const std::string &
  Expression<dim>::path() const
  {
    return entry;
  }



  template class Expression<1>;
  template class Expression<2>;
  template class Expression<3>;
} // namespace sulcus
