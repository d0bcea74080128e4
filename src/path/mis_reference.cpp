#include "path/mis_reference.h"

#include <cmath>
#include <vector>

#include "path/light_endpoint.h"

namespace pathlab {

namespace {

double misPowD(MisHeuristic h, double p) {
  switch (h) {
    case MisHeuristic::Balance: return p;
    case MisHeuristic::Power: return p * p;
    case MisHeuristic::None: return p > 0 ? 1.0 : 0.0;
  }
  return p;
}

bool isAtInfinity(const Light& light) {
  return light.type() == LightType::Infinite || light.type() == LightType::DeltaDirection;
}

}  // namespace

void referenceVcmTechniquePdfs(const Scene& scene, const CameraEndpoint& camera,
                               const PathVertex* x, int k, double eta, bool connections,
                               double* pdfs, double* mergePdfs) {
  const Light& light = *x[0].light;
  const LightType lightType = light.type();
  // Directions between neighbours, from vertex i towards vertex j.
  auto dir = [&](int i, int j) { return segmentDirection(x[i], x[j]); };
  // Density of vertex `to` when vertex `at` scatters towards it, coming from vertex `from`.
  auto scatterPdf = [&](int from, int at, int to, TransportMode mode) -> double {
    const PathVertex& v = x[at];
    // Dirac lobes: the directional Dirac factor (and lobe probability, equal both ways) is
    // shared by every technique that samples through it and counts as 1; the conversion to
    // area at `to` is not shared and stays.
    float pdfW = v.delta ? 1.f : v.bsdf.pdf(dir(at, from), dir(at, to), mode);
    return densityAt(pdfW, v, x[to]);
  };

  // Densities of x_i sampled by the light walk (pL) and by the camera walk (pC).
  std::vector<double> pL(k + 1, 0.0), pC(k + 1, 0.0);
  LightEndpointPdfs lp = lightEndpointPdfs(scene, light, x[0], x[1]);
  pL[0] = lp.emitPos;  // s >= 2 and (s = 1, t = 1); s = 1 with t >= 2 uses lp.direct
  if (k >= 1) pL[1] = densityAt(lp.emitDir, x[0], x[1]);
  for (int i = 2; i <= k; ++i) pL[i] = scatterPdf(i - 2, i - 1, i, TransportMode::Importance);
  pC[k] = camera.lensPdf();
  // A camera ray beyond the film (filter sampling at border pixels) has no importance: only the
  // camera-side techniques sample such paths, and their shared direction density counts as 1.
  float cameraPdfDir = camera.pdfDir(x[k].p, dir(k, k - 1));
  const bool outsideFilm = !(cameraPdfDir > 0);
  pC[k - 1] = densityAt(outsideFilm ? 1.f : cameraPdfDir, x[k], x[k - 1]);
  for (int i = k - 2; i >= 0; --i) pC[i] = scatterPdf(i + 2, i + 1, i, TransportMode::Radiance);

  for (int s = 0; s <= k + 1; ++s) {
    int t = k + 1 - s;
    bool possible = true;
    if (k == 1 && isAtInfinity(light) && s != 0) possible = false;
    if (s == 0 && lightType != LightType::Area && lightType != LightType::Infinite)
      possible = false;
    if (t == 0 && !camera.thinLens()) possible = false;
    if (t <= 1 && outsideFilm) possible = false;
    if (s >= 1 && t >= 1) {
      // The connection edge x_{s-1} -- x_s: its ends must not be Dirac BSDFs (lights and the
      // camera are connectible by their own sampling).
      if (s - 1 >= 1 && x[s - 1].delta) possible = false;
      if (s <= k - 1 && x[s].delta) possible = false;
    }
    if (!possible || !connections) {
      pdfs[s] = 0;
      continue;
    }
    double p = 1;
    for (int i = 0; i < s; ++i) p *= (i == 0 && s == 1 && t >= 2) ? double(lp.direct) : pL[i];
    for (int i = s; i <= k; ++i) p *= pC[i];
    pdfs[s] = p;
  }
  if (!mergePdfs) return;
  // Merging at x_i (Georgiev et al. 2012, eq. 19): the light subpath samples x_0 .. x_i (x_0 by
  // emission), the camera subpath x_k .. x_i, and the kernel accepts the pair with probability
  // ~ pi r^2 p_L(x_i); eta = n_VM pi r^2 counts the light paths each camera vertex merges with.
  for (int i = 0; i <= k; ++i) {
    const bool mergeable = i >= 1 && i <= k - 1 && x[i].type == VertexType::Surface &&
                           !x[i].delta && eta > 0;
    double p = mergeable ? eta : 0.0;
    for (int j = 0; j <= i && p > 0; ++j) p *= pL[j];
    for (int j = i; j <= k && p > 0; ++j) p *= pC[j];
    mergePdfs[i] = p;
  }
}

void referenceTechniquePdfs(const Scene& scene, const CameraEndpoint& camera, const PathVertex* x,
                            int k, double* pdfs) {
  referenceVcmTechniquePdfs(scene, camera, x, k, 0, true, pdfs, nullptr);
}

double referenceVcmWeight(const Scene& scene, const CameraEndpoint& camera, const PathVertex* x,
                          int k, double eta, bool connections, bool merge, int index,
                          MisHeuristic heuristic) {
  std::vector<double> pdfs(k + 2), mergePdfs(k + 1);
  referenceVcmTechniquePdfs(scene, camera, x, k, eta, connections, pdfs.data(), mergePdfs.data());
  double sum = 0;
  for (double p : pdfs) sum += misPowD(heuristic, p);
  for (double p : mergePdfs) sum += misPowD(heuristic, p);
  double own = merge ? mergePdfs[index] : pdfs[index];
  return sum > 0 ? misPowD(heuristic, own) / sum : 0.0;
}

double referenceMisWeight(const Scene& scene, const CameraEndpoint& camera, const PathVertex* x,
                          int k, int s, MisHeuristic heuristic) {
  std::vector<double> pdfs(k + 2);
  referenceTechniquePdfs(scene, camera, x, k, pdfs.data());
  double sum = 0;
  for (double p : pdfs) sum += misPowD(heuristic, p);
  return sum > 0 ? misPowD(heuristic, pdfs[s]) / sum : 0.0;
}

}  // namespace pathlab
