#ifndef sulcus_base_expression_h
#define sulcus_base_expression_h

#include <deal.II/base/function_parser.h>
#include <deal.II/base/point.h>

#include <memory>
#include <string>

namespace sulcus
{
  using namespace dealii;

  /**
   * A scalar expression of the variables "x,y[,z]" (dim = 2, 3) or of "t"
   * (dim = 1), read from a parameter and checked at once: FunctionParser in
   * deal.II 9.4 parses lazily, so a typo would otherwise surface only in
   * the middle of a run. Errors are InputError naming the parameter path.
   */
  template <int dim>
  class Expression
  {
  public:
    /**
     * Parse @p text; @p entry_path names the parameter in messages.
     * Evaluates once at the origin to force the parse.
     */
    void
    initialize(const std::string &text, const std::string &entry_path);

    /** Value at @p p (for dim = 1: p[0] = t). */
    double
    value(const Point<dim> &p) const;

    /** Value of an expression of t (only for dim = 1). */
    double
    operator()(double t) const;

    /** The expression as written. */
    const std::string &
    text() const;

    /** The parameter path it came from. */
    const std::string &
    path() const;

  private:
    std::string                                expression;
    std::string                                entry;
    std::shared_ptr<const FunctionParser<dim>> parser;
  };
} // namespace sulcus

#endif
