#ifndef sulcus_base_plugins_h
#define sulcus_base_plugins_h

#include <deal.II/base/parameter_handler.h>

#include <sulcus/base/input_error.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sulcus
{
  /**
   * The implementations of one interface (a scene, a model term, a
   * postprocessor, a time integrator), each registered by the file that
   * defines it with SULCUS_REGISTER_PLUGIN, as ASPECT's plugins are. Adding
   * an implementation is then one new file: its class, its parameters and
   * the registration line; nothing else names it (doc/architecture.md).
   *
   * Entries are kept in the order of their @p position, then of their name,
   * so that what depends on the order (the summation order of the model
   * terms, the listing of --print-parameters) does not depend on the order
   * in which the linker runs the registrations.
   */
  template <typename Interface>
  class PluginList
  {
  public:
    struct Entry
    {
      /** The name a parameter file selects it by. */
      std::string name;
      /** One sentence for the documentation of the selection. */
      std::string description;
      /** Lower first; ties are ordered by name. */
      int position = 0;
      /** Declare the parameters of the implementation (may be empty). */
      std::function<void(dealii::ParameterHandler &)> declare_parameters;
      std::function<std::unique_ptr<Interface>()>     create;
    };

    /** Register an implementation (at static initialisation). */
    static bool
    add(Entry entry)
    {
      auto &list = entries_();
      list.push_back(std::move(entry));
      std::stable_sort(list.begin(),
                       list.end(),
                       [](const Entry &a, const Entry &b)
                       {
                         return a.position < b.position
                                || (a.position == b.position
                                    && a.name < b.name);
                       });
      return true;
    }

    static const std::vector<Entry> &
    entries()
    {
      return entries_();
    }

    /** "a|b|c": the names, for a Patterns::Selection. */
    static std::string
    pattern()
    {
      std::string p;
      for (const auto &e : entries())
        p += (p.empty() ? "" : "|") + e.name;
      return p;
    }

    /** "'a': what a does. 'b': ...": for the documentation of a selection. */
    static std::string
    documentation()
    {
      std::string d;
      for (const auto &e : entries())
        d += (d.empty() ? "'" : " '") + e.name + "': " + e.description;
      return d;
    }

    /** Declare the parameters of every registered implementation. */
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      for (const auto &e : entries())
        if (e.declare_parameters)
          e.declare_parameters(prm);
    }

    /**
     * A new object of the implementation called @p name; an InputError on
     * the parameter @p entry_path if there is none.
     */
    static std::unique_ptr<Interface>
    create(const std::string &name, const std::string &entry_path)
    {
      for (const auto &e : entries())
        if (e.name == name)
          return e.create();
      throw InputError(entry_path,
                       "unknown name '" + name + "' (known: " + pattern()
                         + ")");
    }

    /**
     * Declare the entry @p entry of subsection @p subsection that selects
     * one of the registered implementations (default @p default_name),
     * documented by @p what and the implementations' descriptions; then
     * the parameters of every implementation.
     */
    static void
    declare_selection(dealii::ParameterHandler &prm,
                      const std::string        &subsection,
                      const std::string        &entry,
                      const std::string        &default_name,
                      const std::string        &what)
    {
      prm.enter_subsection(subsection);
      prm.declare_entry(entry,
                        default_name,
                        dealii::Patterns::Selection(pattern()),
                        what + " " + documentation());
      prm.leave_subsection();
      declare_parameters(prm);
    }

    /**
     * The implementation that `subsection/entry` of @p prm selects, with
     * its parameters parsed.
     */
    static std::unique_ptr<Interface>
    create_selected(dealii::ParameterHandler &prm,
                    const std::string        &subsection,
                    const std::string        &entry)
    {
      prm.enter_subsection(subsection);
      const std::string name = prm.get(entry);
      prm.leave_subsection();
      auto object = create(name, subsection + "/" + entry);
      object->parse_parameters(prm);
      return object;
    }

  private:
    /** Constructed on first use, so that registration order is safe. */
    static std::vector<Entry> &
    entries_()
    {
      static std::vector<Entry> list;
      return list;
    }
  };
} // namespace sulcus

#define SULCUS_PLUGIN_CONCAT_(a, b) a##b
#define SULCUS_PLUGIN_CONCAT(a, b) SULCUS_PLUGIN_CONCAT_(a, b)

/**
 * Register the class template @p Class, derived from @p Interface<dim>, for
 * dim = 2 and 3 under @p name, with @p description and @p position (see
 * PluginList). @p Class must be default-constructible and have a static
 * declare_parameters(ParameterHandler &).
 */
#define SULCUS_REGISTER_PLUGIN(Interface, Class, name, description, position) \
  namespace                                                                   \
  {                                                                           \
    const bool SULCUS_PLUGIN_CONCAT(sulcus_registered_, __COUNTER__)          \
      = ::sulcus::PluginList<Interface<2>>::add(                              \
          {name,                                                              \
           description,                                                       \
           position,                                                          \
           &Class<2>::declare_parameters,                                     \
           []() -> std::unique_ptr<Interface<2>>                              \
           { return std::make_unique<Class<2>>(); }})                         \
        && ::sulcus::PluginList<Interface<3>>::add(                           \
          {name,                                                              \
           description,                                                       \
           position,                                                          \
           &Class<3>::declare_parameters,                                     \
           []() -> std::unique_ptr<Interface<3>>                              \
           { return std::make_unique<Class<3>>(); }});                        \
  }

#endif
