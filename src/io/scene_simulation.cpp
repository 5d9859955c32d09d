// `simulation:` section: time step (checked against the Rayleigh time), run length, output, contact options.
#include <sstream>

#include "core/timestep.h"
#include "io/scene_sections.h"

namespace spudsim {

namespace {

void read_contact(const Field& f, ContactLawOptions& o) {
  f.allow_only({"coulomb_cap", "friction_load", "clip_attractive_normal", "rolling_model"});
  if (const auto c = f.get("coulomb_cap"))
    o.coulomb_cap = c->choice({"tangential_spring", "total_tangential"}) == 0 ? CoulombCap::kTangentialSpring
                                                                              : CoulombCap::kTotalTangential;
  if (const auto c = f.get("friction_load"))
    o.friction_load = c->choice({"compressive_only", "absolute_normal"}) == 0 ? FrictionLoad::kCompressiveOnly
                                                                              : FrictionLoad::kAbsoluteNormal;
  if (const auto c = f.get("clip_attractive_normal")) o.clip_attractive_normal = c->boolean();
  if (const auto c = f.get("rolling_model"))
    o.rolling_model =
        c->choice({"edem", "liggghts"}) == 0 ? RollingModel::kEdemOwnAngularVelocity : RollingModel::kLiggghtsRelative;
}

void read_guard(const Field& f, GuardSettings& g) {
  f.allow_only({"mode", "max_speed", "max_overlap", "max_initial_overlap", "max_step_travel"});
  if (const auto m = f.get("mode")) g.mode = GuardMode(m->choice({"stop", "warn", "off"}));
  if (const auto v = f.get("max_speed")) g.max_speed = v->positive();  // m/s
  if (const auto v = f.get("max_overlap")) {
    g.max_overlap = v->positive();
    if (g.max_overlap > 1.0) v->fail("expected a fraction of the radius in (0, 1], got " + v->text());
  }
  if (const auto v = f.get("max_initial_overlap")) {
    g.max_initial_overlap = v->positive();
    if (g.max_initial_overlap > 1.0) v->fail("expected a fraction of the radius in (0, 1], got " + v->text());
  }
  if (const auto v = f.get("max_step_travel")) g.max_step_travel = v->positive();
}

// Fails at `dt` when it exceeds the stable fraction of the smallest Rayleigh time of the templates.
void check_rayleigh(const Field& dt_field, const Model& model) {
  const double rayleigh = rayleigh_time(model.materials, model.templates);  // s; infinite without templates
  const double limit = model.max_rayleigh_fraction * rayleigh;
  if (model.dt > limit) {
    std::ostringstream m;
    m << "expected dt <= " << limit << " s (max_rayleigh_fraction " << model.max_rayleigh_fraction
      << " of the Rayleigh time " << rayleigh << " s of the smallest sphere), got " << model.dt << " s ("
      << 100.0 * model.dt / rayleigh << " % of the Rayleigh time)";
    dt_field.fail(m.str());
  }
}

}  // namespace

void read_simulation(const Field& f, Model& model, RunSettings& run) {
  f.allow_only({"dt", "duration", "gravity", "output_interval", "checkpoint_interval", "seed", "restart_jitter",
                "restart_from", "impact_speed_floor", "max_rayleigh_fraction", "contact", "broadphase_margin",
                "friction_variability", "guard"});
  if (const auto g = f.get("guard")) read_guard(*g, run.guard);
  const Field dt = f.at("dt");
  model.dt = dt.positive();                    // s
  run.duration = f.at("duration").positive();  // s
  const Field output = f.at("output_interval");
  run.output_interval = output.positive();  // s
  if (run.output_interval < model.dt) output.fail("expected output_interval >= dt (" + dt.text() + " s)");
  if (const auto c = f.get("checkpoint_interval")) {
    run.checkpoint_interval = c->positive();  // s
    if (*run.checkpoint_interval < model.dt) c->fail("expected checkpoint_interval >= dt (" + dt.text() + " s)");
  }
  if (const auto g = f.get("gravity")) model.gravity = g->vec3();  // m/s^2
  if (const auto s = f.get("seed")) run.seed = s->unsigned_integer();
  if (const auto j = f.get("restart_jitter")) run.restart_jitter = j->non_negative();  // m/s
  if (const auto r = f.get("restart_from")) {
    run.restart_from = r->text();
    if (run.restart_from.empty()) r->fail("expected a checkpoint file's path");
  }
  if (const auto i = f.get("impact_speed_floor")) run.impact_speed_floor = i->non_negative();  // m/s
  if (const auto m = f.get("broadphase_margin")) model.broadphase_margin = m->non_negative();  // m
  if (const auto c = f.get("contact")) read_contact(*c, model.contact);
  if (const auto v = f.get("friction_variability")) {
    v->allow_only({"static_cv", "rolling_cv"});
    // A cv of 0.5 already puts 2.3 % of the potatoes at the factor's floor of 0 (z < -2 is cut off, so
    // only above 0.5): beyond it the distribution is no longer what was asked for.
    for (const char* key : {"static_cv", "rolling_cv"})
      if (const auto cv = v->get(key); cv && cv->non_negative() > 0.5)
        cv->fail("expected a coefficient of variation in [0, 0.5] (the factor 1 + cv z, z in [-2, 2], stays >= 0)");
    if (const auto cv = v->get("static_cv")) model.friction_variability.static_cv = cv->non_negative();
    if (const auto cv = v->get("rolling_cv")) model.friction_variability.rolling_cv = cv->non_negative();
  }
  model.friction_variability.seed = run.seed;  // the lot of potatoes: each replicate seed draws its own
  if (const auto r = f.get("max_rayleigh_fraction")) {
    model.max_rayleigh_fraction = r->positive();
    if (model.max_rayleigh_fraction > 1.0) r->fail("expected a fraction in (0, 1], got " + r->text());
  }
  check_rayleigh(dt, model);
}

}  // namespace spudsim
