#ifndef sulcus_refinement_mesh_adaptor_h
#define sulcus_refinement_mesh_adaptor_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/timer.h>

#include <sulcus/base/checkpoint_record.h>
#include <sulcus/refinement/refinement_parameters.h>
#include <sulcus/refinement/refinement_strategy.h>

#include <fstream>
#include <functional>
#include <memory>
#include <string>

namespace sulcus
{
  template <int dim>
  class Discretisation;
  template <int dim>
  class Model;
  template <int dim>
  class TimeIntegrator;

  /**
   * Adaptive refinement while a stage grows (RefinementParameters): marks
   * cells by the selected criteria, carries the integrator's state and
   * the material points' history to the new mesh, has the stage rebuild
   * its system, and lets the integrator re-equilibrate at the same t,
   * reporting the energy before, after the transfer and after
   * re-equilibration (adaptation.csv). Cells and families whose transfer
   * would invert the state are left as they are (TransferGuard).
   */
  template <int dim>
  class MeshAdaptor
  {
  public:
    /**
     * @p rebuild rebuilds everything that depends on the mesh (it is called
     * on the new mesh before the state is interpolated); @p minimum_level
     * is the coarsest level allowed when the parameters do not set one.
     */
    MeshAdaptor(const RefinementParameters &parameters,
                unsigned int                minimum_level,
                Discretisation<dim>        &discretisation,
                Model<dim>                 &model,
                TimeIntegrator<dim>        &integrator,
                std::function<void()>       rebuild,
                const std::string          &output_directory,
                TimerOutput                &timer,
                const ConditionalOStream   &pcout,
                bool                        resumed = false);

    /**
     * Refine with the layer criterion for h(0) until it holds (or the
     * maximum level stops it), before growth starts: nothing is coarsened
     * and nothing needs solving (u = 0).
     */
    void
    adapt_initial_mesh();

    /**
     * Count an accepted step at @p t and adapt if the interval has passed,
     * the stage is not at its end (@p last) and the integrator allows it;
     * @p energy is the state's energy (for the report).
     */
    void
    step_accepted(double t, bool last, double energy);

    /** The steps counted since the last adaptation ("adaptor."). */
    void
    save_state(CheckpointRecord &record) const;

    void
    load_state(const CheckpointRecord &record);

  private:
    /** One adaptation at @p t; false if no cell was marked. */
    bool
    adapt(double t, bool initial, double energy_before);

    RefinementParameters                     prm;
    Discretisation<dim>                     &disc;
    Model<dim>                              &model;
    TimeIntegrator<dim>                     &integrator;
    std::function<void()>                    rebuild;
    TimerOutput                             &timer;
    const ConditionalOStream                &pcout;
    std::unique_ptr<RefinementStrategy<dim>> strategy;
    /** One row per adaptation (rank 0 only). */
    std::ofstream log;
    unsigned int  steps_since = 0;
  };
} // namespace sulcus

#endif
