// The contact room's step module: it hands the step's contact elements to
// each solve (ContactContribution), after each converged step it writes the
// per-particle contact results (ContactFields) from them, and reports the
// contact statistics and the resultant contact force on every body.
#include <pfem/contact/contact.h>
#include <pfem/contact/contact_contribution.h>
#include <pfem/core/format.h>
#include <pfem/core/step_module.h>
#include <pfem/system/step_result.h>

#include <iomanip>
#include <limits>
#include <ostream>

namespace pfem
{
  template <int dim>
  class ContactReport : public StepModule<dim>
  {
  public:
    void
      read_model(const ModelDescription<dim> &model) override
    {
      on = run_contact(model).get_parameters().enabled;
    }
    bool
      enabled() const override
    {
      return on;
    }

    void
      initialize(StepContext<dim> &ctx) override
    {
      ContactFields<dim> declare(ctx.cloud);
      const unsigned int n_bodies = ctx.model.n_bodies;
      summary.body_force.assign(n_bodies, Tensor<1, dim>());
      // On a graded mesh the prior gap (a multiple of a body's median
      // spacing) can exceed the detection distance where the spacing is
      // fine: there contact would start before it is detected.
      const Contact<dim>       &contact = run_contact(ctx.model);
      const ContactParameters  &prm     = contact.get_parameters();
      const ParticleCloud<dim> &cloud   = ctx.cloud;
      if (!ctx.root || n_bodies < 2)
        return;
      std::vector<double> h_min(n_bodies, std::numeric_limits<double>::max());
      for (unsigned int p = 0; p < cloud.size(); ++p)
        if (cloud.alpha_size[p] > 0.)
          h_min[cloud.body[p]] =
            std::min(h_min[cloud.body[p]], cloud.alpha_size[p]);
      for (unsigned int a = 0; a < n_bodies; ++a)
        for (unsigned int b = a + 1; b < n_bodies; ++b)
          {
            const double h = std::min(h_min[a], h_min[b]);
            if (contact.prior_gap(a, b) >= 0.9 * prm.detection_distance * h)
              ctx.out << "warning: the contact prior gap of bodies " << a + 1
                      << "-" << b + 1 << " (" << contact.prior_gap(a, b)
                      << " m) is close to or above the detection distance "
                      << "where their spacing is finest ("
                      << prm.detection_distance * h
                      << " m): lower Contact/Prior gap or raise "
                         "Contact/Detection distance (and Meshing/Contact "
                         "band)\n";
          }
    }

    void
      write_header(const StepContext<dim> &ctx,
                   std::ostream           &out) const override
    {
      const unsigned int n_bodies = ctx.model.n_bodies;
      if (n_bodies < 2)
        return;
      out << "  contact prior gap:";
      for (unsigned int a = 0; a < n_bodies; ++a)
        for (unsigned int b = a + 1; b < n_bodies; ++b)
          out << (a + b > 1 ? "," : "") << " bodies " << a + 1 << "-" << b + 1
              << " " << run_contact(ctx.model).prior_gap(a, b) << " m";
      out << "\n";
    }

    void
      add_contributions(const StepContext<dim>                 &ctx,
                        std::vector<SystemContribution<dim> *> &list) override
    {
      contribution.set_elements(step_contact_elements(ctx));
      list.push_back(&contribution);
    }
    void
      after_solve(StepContext<dim> &ctx) override
    {
      summary = run_contact(ctx.model).update_particles(
        step_contact_elements(ctx), ctx.result->delta_u, ctx.dt, ctx.cloud);
      self_contact          = step_contact_detection(ctx).self_contact;
      active_set_iterations = ctx.result->active_set_iterations;
      energy                = ctx.result->contact_energy;
      friction_work += summary.tangential_work;
    }

    void
      add_statistics(const StepContext<dim> &, Statistics &row) const override
    {
      row.add("self_contact_elements", self_contact);
      row.add("contact_active", summary.active);
      row.add("contact_stick", summary.stick);
      row.add("contact_slip", summary.slip);
      row.add("active_set_iterations", active_set_iterations);
      row.add("contact_energy", energy);
      row.add("friction_work", friction_work);
      row.add("contact_gap", summary.contact_gap);
      for (unsigned int b = 0; b < summary.body_force.size(); ++b)
        for (unsigned int d = 0; d < dim; ++d)
          row.add("contact_force_" + std::to_string(b + 1) + "_" + axis_name(d),
                  summary.body_force[b][d]);
    }

    void
      write_summary(const StepContext<dim> &, std::ostream &out) const override
    {
      for (unsigned int b = 0; b < summary.body_force.size(); ++b)
        if (summary.body_force[b].norm() > 0.)
          {
            out << "contact force on body " << b + 1 << ": "
                << format_vector<dim>(summary.body_force[b]) << " N\n";
          }
    }

    void
      fill_summary(const StepContext<dim> &, RunSummary<dim> &s) const override
    {
      s.parts.put(summary);
    }

    void
      declare_checkpoint(CheckpointItems &items) override
    {
      items.add("body_force", summary.body_force);
      items.add("friction_work", friction_work);
    }

  private:
    bool                on = false;
    ContactSummary<dim> summary;
    unsigned int        self_contact = 0, active_set_iterations = 0;
    double              energy = 0.;
    /// the tangential work of contact since t = 0, J
    double                   friction_work = 0.;
    ContactContribution<dim> contribution;
  };

  PFEM_REGISTER_STEP_MODULE(ContactReport,
                            "contact",
                            20,
                            40,
                            "per-particle contact results, contact "
                            "statistics and the contact force on each body")
} // namespace pfem
