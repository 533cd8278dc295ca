// The transfer's report of the new elements whose particles' mean
// deformation gradient was inverted (transfer.h,
// particles_to_integration_points): such an element, typically in a chip
// that broke off and turned, takes R U from its particles' stretches and
// rotations instead, and the run says so at the step and in its report.
#include <pfem/core/step_module.h>
#include <pfem/system/step_result.h>

#include <deal.II/base/mpi.h>

#include <ostream>

namespace pfem
{
  template <int dim>
  class RebuiltDeformation : public StepModule<dim>
  {
  public:
    void
      after_update(StepContext<dim> &ctx) override
    {
      if (ctx.result == nullptr)
        return;
      const StepResult<dim> &r = *ctx.result;
      unsigned int           n = 0;
      for (unsigned int c = 0; c < r.old_states.size(); ++c)
        if (r.old_states[c].rebuilt_deformation &&
            (r.cell_owned.empty() || r.cell_owned[c]))
          ++n;
      n = Utilities::MPI::sum(n, ctx.comm);
      if (n == 0)
        return;
      total += n;
      if (ctx.root)
        ctx.out << "step " << ctx.step << ": " << n
                << (n == 1 ? " new element" : " new elements")
                << " whose particles' mean deformation gradient was inverted "
                   "(particles turned far apart, as in a chip breaking off) "
                   "took R U from their stretches and rotations instead\n";
    }

    void
      write_summary(const StepContext<dim> &, std::ostream &out) const override
    {
      if (total > 0)
        out << "transfer: " << total
            << " new elements took a rebuilt deformation gradient (their "
               "particles' mean was inverted; since the start of this run "
               "or its resume)\n";
    }

  private:
    unsigned long total = 0;
  };

  PFEM_REGISTER_STEP_MODULE(RebuiltDeformation,
                            "rebuilt_deformation",
                            96,
                            96,
                            "says which steps gave new elements a rebuilt "
                            "deformation gradient (their particles' mean "
                            "F inverted)")
} // namespace pfem
