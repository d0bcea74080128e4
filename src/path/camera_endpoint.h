// The camera as an end point of paths (Veach thesis §8.1.1, pbrt-v4 book §16.1.1): the lens
// vertex of camera subpaths, importance-side densities for MIS, and — for a thin lens — the
// lens as a surface that light subpaths can hit (the t = 0 techniques of BDPT).
//
// The lens is a disk of radius lensRadius in the camera-space plane z = 0, facing +z. It is a
// *transparent* sensor: light subpaths that cross it are recorded and continue, because the scene
// the path tracer renders has no camera body either (an opaque lens would cast a shadow that
// camera-side techniques never see). A pinhole has no area: t = 0 is impossible and its vertex
// is a Dirac delta in position, represented by density 1 (docs/bdpt.md).
//
// Only cameras that provide importance (PerspectiveCamera) qualify.
#pragma once

#include "camera/camera.h"
#include "core/transform.h"
#include "path/path_vertex.h"

namespace pathlab {

class CameraEndpoint {
 public:
  // Throws InputError unless the camera is a perspective camera (the only one with We).
  explicit CameraEndpoint(const Camera& camera);

  const Camera& camera() const { return camera_; }
  bool thinLens() const { return lensRadius_ > 0; }
  // Area density of the lens point (uniform on the lens; 1 for the pinhole's delta).
  float lensPdf() const { return lensPdf_; }
  const Normal3f& lensNormal() const { return nLens_; }

  // The camera vertex of a camera ray (its origin on the lens).
  PathVertex vertex(const Ray& ray) const;
  // Solid-angle density with which camera rays from lens point pLens take direction w (pdfWe),
  // times the sample-count ratio below. Used for MIS only.
  float pdfDir(const Point3f& pLens, const Vec3f& w) const {
    float pdfPos, pdfDirection;
    camera_.pdfWe(Ray{pLens, w}, &pdfPos, &pdfDirection);
    return pdfDirection * countRatio_;
  }
  // MIS compares techniques by (sample count x density). pdfWe is uniform over the film, so with
  // one camera path per pixel and as many light paths as pixels (BDPT, the light tracer) the
  // counts cancel. An estimator tracing nLight light paths for nPixels camera paths (VCM's
  // "lightpathsperiteration") passes nPixels / nLight: the camera-side techniques' densities,
  // which all contain exactly one camera direction density, are scaled by it (Veach thesis
  // eq. 9.13 with n_i != n_j).
  void setCameraToLightPathRatio(float ratio) { countRatio_ = ratio; }
  // The same density from the importance We of that ray and its cosine at the lens: cameras
  // whose rays carry weight We cos / (pdfPos pdfDir) = 1 (pbrt-v4's and pathlab's perspective
  // camera, eqs. 16.3/16.4 of the book) have pdfDir = We cos / pdfPos. Saves re-projecting the
  // ray after Camera::sampleWi has done so.
  float pdfDirFromImportance(const RGB& We, float cosLens) const {
    return We.r * cosLens / lensPdf_ * countRatio_;
  }
  // Where `ray` crosses the lens disk for t in (0, tMax) (thin lens only); false otherwise.
  bool intersectLens(const Ray& ray, float tMax, float* tLens) const;

 private:
  const Camera& camera_;
  Transform cameraFromWorld_;
  float lensRadius_ = 0, lensPdf_ = 1;
  float countRatio_ = 1;
  Normal3f nLens_;
};

}  // namespace pathlab
