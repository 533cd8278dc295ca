// The reaction force on the particles of every boundary condition (the
// residual of the constrained degrees of freedom, N; N/m in 2D).
#include <pfem/bodies/body.h>
#include <pfem/core/format.h>
#include <pfem/core/step_module.h>
#include <pfem/postprocess/summaries.h>
#include <pfem/system/step_result.h>

#include <ostream>

namespace pfem
{
  template <int dim>
  class Reactions : public StepModule<dim>
  {
  public:
    void
      read_model(const ModelDescription<dim> &model) override
    {
      reactions.assign(model.conditions.size(), Tensor<1, dim>());
    }
    bool
      enabled() const override
    {
      return !reactions.empty();
    }

    void
      after_solve(StepContext<dim> &ctx) override
    {
      reactions = ctx.result->reactions;
    }

    void
      add_statistics(const StepContext<dim> &, Statistics &row) const override
    {
      for (unsigned int c = 0; c < reactions.size(); ++c)
        for (unsigned int d = 0; d < dim; ++d)
          row.add("reaction_" + std::to_string(c + 1) + "_" + axis_name(d),
                  reactions[c][d]);
    }

    void
      write_summary(const StepContext<dim> &ctx,
                    std::ostream           &out) const override
    {
      for (unsigned int c = 0; c < reactions.size(); ++c)
        if (ctx.model.conditions[c].is_constraint())
          out << "reaction on boundary condition " << c + 1 << ": "
              << format_vector<dim>(reactions[c]) << " N\n";
    }

    void
      fill_summary(const StepContext<dim> &, RunSummary<dim> &s) const override
    {
      s.parts.put(ReactionSummary<dim>{reactions});
    }

    void
      declare_checkpoint(CheckpointItems &items) override
    {
      items.add("reactions", reactions);
    }

  private:
    std::vector<Tensor<1, dim>> reactions;
  };

  PFEM_REGISTER_STEP_MODULE(Reactions,
                            "reactions",
                            40,
                            20,
                            "reaction force of every boundary condition")
} // namespace pfem
