// The integrator interface and the registry that maps names ("path", "normals", ...) to
// constructors. An integrator is one way of sampling the path integral; all of them read the
// same Scene and write the same Film.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "render/render_control.h"
#include "render/render_options.h"
#include "render/scene.h"
#include "scene/param_set.h"

namespace pathlab {

class Integrator {
 public:
  virtual ~Integrator() = default;
  // Renders into scene.film. Must honour control.stop and control.timeBudget, fill stats.
  virtual void render(const Scene& scene, RenderControl& control, RenderStats& stats) = 0;

  // State beyond the film that a resumed render needs (render/checkpoint.h), e.g. SPPM's
  // per-pixel photon statistics. checkpointState() is called between passes (from
  // control.passCompleted) and after render(); restoreCheckpointState() before render(), with
  // the bytes checkpointState() returned. Integrators whose whole state is the film keep the
  // empty defaults.
  virtual std::string checkpointState() const { return {}; }
  virtual void restoreCheckpointState(const std::string& bytes) {}
};

// Declared parameters, so `--set key=value` can be typed without guessing and unknown keys get a
// clear error.
struct IntegratorParamSpec {
  std::string name;
  std::string type;  // "integer", "float", "bool", "string"
  std::string help;
};

struct IntegratorInfo {
  std::string name;
  std::string description;
  std::vector<IntegratorParamSpec> params;
  std::function<std::unique_ptr<Integrator>(const ParamSet& params, const SourceLoc& loc)> create;
};

const std::vector<IntegratorInfo>& integratorRegistry();
const IntegratorInfo* findIntegrator(const std::string& name);

// Creates the integrator named by the entity. Unknown names: warning with file:line and the
// path tracer as fallback (pbrt-v4 would error; we keep rendering and say so).
std::unique_ptr<Integrator> createIntegrator(const SceneEntity& entity);

// The integrator entity to run, named by what actually runs: the scene file's, or --integrator's.
// Switching integrators (or falling back to "path" for an integrator pathlab does not have, with a
// warning) keeps the scene's Integrator parameters that the running one declares — maxdepth
// first of all, so a comparison compares the same light transport — and drops the rest with one
// note naming them. Then --maxdepth and --set are applied. Throws InputError for an unknown
// --integrator or --set key.
SceneEntity resolveIntegratorEntity(const SceneEntity& fromFile, const RenderOptions& options);

// Applies `--set key=value` to an integrator's parameters using the declared types. Throws
// InputError for unknown keys or values that do not parse as the declared type.
void applyIntegratorOverride(const IntegratorInfo& info, ParamSet* params, const std::string& key,
                             const std::string& value);

}  // namespace pathlab
