// Per-technique images of BDPT (Veach thesis fig. 10.3/10.4; pbrt-v4's visualizestrategies and
// visualizeweights): for every path length k = 1 .. maxLength and every technique (s, t) with
// s + t - 1 = k, the MIS-weighted and the unweighted contribution. Weighted images of all
// techniques add up to the BDPT image (for the lengths covered); unweighted images of one length
// each estimate the same length-k image, wherever that technique can sample the paths.
//
// Storage is compact (float RGB per technique and kind, plus one shared sum of filter weights), so
// it is ~24 bytes per pixel per technique: maxLength 5 (25 techniques) costs ~600 bytes per pixel.
// Camera-side techniques (t >= 2) accumulate like Film::addSample (weighted mean with the camera
// sample's filter weight, the shared weight sum being the same for all techniques); t <= 1
// techniques splat through the film's filter like Film::addSplat.
#pragma once

#include <string>
#include <vector>

#include "core/rgb.h"
#include "film/film.h"

namespace pathlab {

class TechniqueImages {
 public:
  TechniqueImages(const Film& film, int maxLength);

  int maxLength() const { return maxLength_; }
  bool covers(int s, int t) const { return s + t - 1 >= 1 && s + t - 1 <= maxLength_; }

  // Once per camera sample, whatever its techniques contributed.
  void addCameraWeight(Point2i pixel, float filterWeight);
  // t >= 2. One thread per pixel at a time (the render loop's guarantee).
  void addSample(int s, int t, Point2i pixel, float filterWeight, const RGB& weighted,
                 const RGB& unweighted);
  // t <= 1. Thread-safe.
  void addSplat(int s, int t, Point2f pRaster, const RGB& weighted, const RGB& unweighted);

  // The image of technique (s, t); splatScale as for Film::image.
  Image image(int s, int t, bool weighted, float splatScale) const;

  // Writes DIR/<prefix>_k<k>_s<s>_t<t>_{weighted,unweighted}.exr for the selected kinds, and
  // for each kind written a grid DIR/<prefix>_techniques_{weighted,unweighted}.png: rows by
  // length k, columns by s, each row exposed for the mean of its own length-k image. Returns the
  // files. With `merging` the images hold merging techniques (VCM) and are named
  // <prefix>_k<k>_x<i>_...: the merge at path vertex x_i (light side: x_0 .. x_i, camera side:
  // x_i .. x_k) is stored as technique (s = i + 1, t = k - i), so column s of the grid shows
  // merges at x_{s-1}.
  std::vector<std::string> write(const std::string& dir, float splatScale, bool weighted,
                                 bool unweighted, const std::string& prefix = "bdpt",
                                 bool merging = false) const;

 private:
  int techniqueIndex(int s, int t) const;  // (s, t) -> 0 .. count-1
  size_t pixelIndex(Point2i p) const;

  const Film& film_;
  int maxLength_;
  int width_, height_;
  Point2i origin_;
  std::vector<float> sumW_;                  // per pixel
  std::vector<std::vector<float>> weighted_;  // per technique: 3 floats per pixel
  std::vector<std::vector<float>> unweighted_;
};

}  // namespace pathlab
