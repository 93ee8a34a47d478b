// Stochastic progressive photon mapping (Knaus & Zwicker 2011), the probabilistic formulation:
// every iteration is an independent photon-mapping estimate with the global radius
//   r_i^2 = r_1^2 * prod_{k=1}^{i-1} (k + alpha) / (k + 1),
// and the image is the running average of the estimates. Consumes one SegmentBatch per iteration.
#pragma once

#include "image/image.h"
#include "sppm/photon_grid.h"
#include "sppm/visible_points.h"
#include "trace/segment_batch.h"

#include <atomic>

namespace ls {

struct SppmSettings {
    int width = 512;                  // pixels
    int height = 512;                 // pixels
    float alpha = 2.0f / 3.0f;        // radius reduction, (0, 1)
    float initialRadius = 0;          // r_1 in metres; 0 = automatic (see automaticRadius)
    uint64_t photonsPerPass = 100000; // only used for the automatic radius
    int maxCameraDepth = 16;          // specular bounces followed from the camera
    uint64_t seed = 1;                // camera sample seed
    Selection selection; // photons the image shows; other than `all`, the emission the camera
                         // sees directly is left out (it is no photon)
};

// r_1 such that a pass of `photonsPerPass` photons spread over the scene's surface area puts about
// `targetPhotons` photons into a gather disc, clamped to [1e-4, 0.05] x the scene diagonal.
float automaticRadius(const Scene& scene, uint64_t photonsPerPass, float targetPhotons = 20.0f);

class SppmRenderer final : public SegmentConsumer {
public:
    SppmRenderer(const Accel& accel, const Camera& camera, SppmSettings settings);

    // One iteration: camera visible points for the batch's pass, then the gather.
    void consume(const SegmentBatch& batch, ThreadPool& pool) override;
    // The same in two halves, for a caller that lets readers at the image meanwhile.
    // gatherPass() computes the pass's estimates for the current camera into scratch space that
    // nothing else reads (it changes nothing image(), irradiance(), iterations() or
    // currentRadius() show); commitPass() adds them to the running average. When `abandon`
    // becomes true the gather stops early and returns false (a camera change has made it
    // worthless); an abandoned gather must not be committed.
    bool gatherPass(const SegmentBatch& batch, ThreadPool& pool,
                    const std::atomic<bool>* abandon = nullptr);
    void commitPass();

    int iterations() const { return iterations_; }
    float currentRadius() const; // radius of the next iteration (m)
    // Running average radiance, W/(m^2 sr), linear RGB.
    Image image() const;
    // Running average irradiance at each pixel's visible point (the first diffuse or glossy
    // surface along the camera path), W/m^2, from the photons gathered there; x kLumensPerWatt
    // x luminance gives the illuminance in lux a light meter would read there. Zero where the
    // camera path found no such surface.
    Image irradiance() const;
    // Clears the image (a camera change); the radius schedule restarts too.
    void reset();
    void setCamera(const Camera& camera);
    // A first look at a new view before its first iteration, at a fraction of an iteration's
    // cost: the batch gathered at one pixel of every `stride` x `stride` block (a camera of
    // width/stride x height/stride pixels), each estimate filling its block. image() and
    // irradiance() show it until the view's first iteration is consumed. It accumulates nothing,
    // so the image the iterations converge to is unchanged.
    void preview(const SegmentBatch& batch, ThreadPool& pool, int stride);
    bool showsPreview() const { return iterations_ == 0 && !previewImage_.data.empty(); }

private:
    // Sums over the photons within `radius` of a visible point, on the side it is seen from:
    // f(wo, wi) x flux (W/sr) and the flux itself (W).
    struct Gathered {
        Rgb reflected, incident;
    };
    // `hood` is the neighbourhood of the point's cell.
    Gathered gather(const VisiblePoint& vp, float radius,
                    const PhotonGrid::Neighbourhood& hood) const;
    Image averaged(const std::vector<double>& sum) const;
    // One iteration's estimates (radiance, irradiance) at the visible points of a width x height
    // camera, gathered with the grid as built for `radius`: out(x, y, radiance, irradiance) for
    // every pixel, from the pool's threads, each pixel once.
    template <class Out>
    void estimate(const std::vector<VisiblePoint>& points, int width, int height, float radius,
                  ThreadPool& pool, Out&& out, const std::atomic<bool>* abandon = nullptr) const;

    const Accel& accel_;
    Camera camera_;
    SppmSettings settings_;
    std::vector<VisiblePoint> points_;
    std::vector<double> sum_;           // sum of per-iteration radiance estimates, RGB per pixel
    std::vector<double> irradianceSum_; // the same for the irradiance at the visible points
    std::vector<float> passRadiance_, passIrradiance_; // gatherPass()'s estimates, RGB per pixel
    Image previewImage_, previewIrradiance_; // empty but between preview() and the next iteration
    PhotonGrid grid_;
    double radius2_ = 0; // r_i^2 of the next iteration
    int iterations_ = 0;
};

} // namespace ls
