#include "metrics/report/scene_render.h"

#include <GL/osmesa.h>
#include <dlfcn.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace nodlab::metrics::report {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

// The geom hit first along the ray that is not on a moving body; -1 distance for none.
double StaticHitDistance(const mjModel* m, const mjData* d, Eigen::Vector3d from,
                         const Eigen::Vector3d& direction) {
  double travelled_m = 0.0;
  for (int attempt = 0; attempt < 16; ++attempt) {
    int geom = -1;
    const double hit_m = mj_ray(m, d, from.data(), direction.data(), nullptr, 1, -1, &geom);
    if (geom < 0 || hit_m < 0.0) return -1.0;
    if (m->body_weldid[m->geom_bodyid[geom]] == 0) return travelled_m + hit_m;
    // A part of the vehicle: step past it and look again.
    const double step_m = hit_m + 1e-3;
    travelled_m += step_m;
    from += step_m * direction;
  }
  return -1.0;
}

// OSMesa is opened only when a picture is rendered: linked into the program, it and the LLVM it
// pulls in cost every nodlab command ~50 MB of resident memory (measured with `nodlab keys`).
// RTLD_GLOBAL lets MuJoCo's GL loader find OSMesaGetProcAddress, as when linked.
struct OsMesa {
  using CreateFn = OSMesaContext (*)(GLenum, GLint, GLint, GLint, OSMesaContext);
  using MakeCurrentFn = GLboolean (*)(OSMesaContext, void*, GLenum, GLsizei, GLsizei);
  using DestroyFn = void (*)(OSMesaContext);

  OsMesa() {
    library = dlopen("libOSMesa.so.8", RTLD_NOW | RTLD_GLOBAL);
    if (!library) throw std::runtime_error(std::string("scene render: ") + dlerror());
    create = reinterpret_cast<CreateFn>(dlsym(library, "OSMesaCreateContextExt"));
    make_current = reinterpret_cast<MakeCurrentFn>(dlsym(library, "OSMesaMakeCurrent"));
    destroy = reinterpret_cast<DestroyFn>(dlsym(library, "OSMesaDestroyContext"));
    if (!create || !make_current || !destroy) {
      throw std::runtime_error("scene render: libOSMesa.so.8 lacks the OSMesa context functions");
    }
  }
  ~OsMesa() {
    if (context) destroy(context);
    // Not dlclose'd: MuJoCo keeps the GL entry points it looked up.
  }
  OsMesa(const OsMesa&) = delete;
  OsMesa& operator=(const OsMesa&) = delete;

  void* library = nullptr;
  CreateFn create = nullptr;
  MakeCurrentFn make_current = nullptr;
  DestroyFn destroy = nullptr;
  OSMesaContext context = nullptr;
};

struct ModelCopy {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataCopy {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

struct RenderState {
  mjvScene scene;
  mjrContext context;
  RenderState() {
    mjv_defaultScene(&scene);
    mjr_defaultContext(&context);
  }
  ~RenderState() {
    mjr_freeContext(&context);
    mjv_freeScene(&scene);
  }
};

void AppendBytes(void* sink, void* bytes, int size) {
  static_cast<std::string*>(sink)->append(static_cast<const char*>(bytes), size);
}

}  // namespace

FreeCameraView ChaseView(const mjModel* model, const mjData* data, const Eigen::Vector3d& p_world_m,
                         double yaw_rad, double preferred_distance_m, double elevation_deg) {
  FreeCameraView view;
  view.lookat_m = p_world_m;
  view.azimuth_deg = yaw_rad * kDegPerRad;
  view.elevation_deg = elevation_deg;
  const double az = yaw_rad, el = elevation_deg / kDegPerRad;
  const Eigen::Vector3d forward(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az),
                                std::sin(el));
  const double hit_m = StaticHitDistance(model, data, p_world_m, -forward);
  // Keep a margin to the wall so that the near clipping plane does not cut into it.
  view.distance_m = hit_m < 0.0 ? preferred_distance_m
                                : std::max(0.5, std::min(preferred_distance_m, 0.85 * hit_m));
  return view;
}

std::string RenderScenePng(const mjModel* model, const mjData* data, const FreeCameraView& view,
                           int width_px, int height_px) {
  std::unique_ptr<mjModel, ModelCopy> m(mj_copyModel(nullptr, model));
  m->vis.global.offwidth = width_px;
  m->vis.global.offheight = height_px;
  std::unique_ptr<mjData, DataCopy> d(mj_copyData(nullptr, m.get(), data));

  OsMesa gl;
  gl.context = gl.create(OSMESA_RGBA, 24, 8, 0, nullptr);
  std::vector<unsigned char> window(static_cast<size_t>(width_px) * height_px * 4);
  if (!gl.context ||
      !gl.make_current(gl.context, window.data(), GL_UNSIGNED_BYTE, width_px, height_px)) {
    throw std::runtime_error("scene render: cannot create an OSMesa context");
  }

  RenderState state;
  mjv_makeScene(m.get(), &state.scene, 4000);
  mjr_makeContext(m.get(), &state.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &state.context);
  if (state.context.currentBuffer != mjFB_OFFSCREEN) {
    throw std::runtime_error("scene render: no off-screen buffer");
  }
  mjvOption options;
  mjv_defaultOption(&options);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  for (int k = 0; k < 3; ++k) camera.lookat[k] = view.lookat_m[k];
  camera.distance = view.distance_m;
  camera.azimuth = view.azimuth_deg;
  camera.elevation = view.elevation_deg;
  mjv_updateScene(m.get(), d.get(), &options, nullptr, &camera, mjCAT_ALL, &state.scene);
  const mjrRect viewport = {0, 0, width_px, height_px};
  mjr_render(viewport, &state.scene, &state.context);

  std::vector<unsigned char> rgb(static_cast<size_t>(width_px) * height_px * 3);
  mjr_readPixels(rgb.data(), nullptr, viewport, &state.context);
  // OpenGL's rows run bottom-up, PNG's top-down.
  const size_t row_bytes = static_cast<size_t>(width_px) * 3;
  std::vector<unsigned char> top_down(rgb.size());
  for (int row = 0; row < height_px; ++row) {
    std::copy_n(rgb.begin() + row_bytes * (height_px - 1 - row), row_bytes,
                top_down.begin() + row_bytes * row);
  }
  std::string png;
  const int ok = stbi_write_png_to_func(AppendBytes, &png, width_px, height_px, 3, top_down.data(),
                                        static_cast<int>(row_bytes));
  if (!ok) throw std::runtime_error("scene render: PNG encoding failed");
  return png;
}

}  // namespace nodlab::metrics::report
