#include "pera/render/renderer_loader.hpp"

#include <dlfcn.h>

#include <cstdint>
#include <filesystem>
#include <mutex>
#include <system_error>

namespace pera::render {

std::vector<std::string> renderer_plugin_candidates(const std::string& exe_path) {
  const std::filesystem::path dir = std::filesystem::path(exe_path).parent_path();
  return {(dir / kRendererPluginFile).string(),
          (dir / ".." / "lib" / "pera" / kRendererPluginFile).lexically_normal().string()};
}

const RendererPlugin& load_renderer_plugin(const std::vector<std::string>& candidates) {
  if (candidates.empty()) throw RendererLoadError("cannot load the renderer: nowhere to look");
  std::string path;
  for (const std::string& c : candidates) {
    std::error_code ec;
    if (std::filesystem::exists(c, ec)) {
      path = c;
      break;
    }
  }
  if (path.empty()) {
    std::string places;
    for (const std::string& c : candidates) places += (places.empty() ? "" : ", ") + c;
    throw RendererLoadError("cannot load the renderer: not found at " + places);
  }
  // Never closed: Mesa keeps threads and atexit handlers that must outlive main.
  void* module = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!module) {
    const char* why = dlerror();
    throw RendererLoadError("cannot load the renderer: " + std::string(why ? why : path));
  }
  dlerror();
  void* entry = dlsym(module, kRendererPluginEntry);
  if (!entry) {
    const char* why = dlerror();
    throw RendererLoadError("cannot load the renderer: " + std::string(why ? why : path));
  }
  const RendererPlugin* plugin =
      reinterpret_cast<RendererPluginEntry*>(reinterpret_cast<std::uintptr_t>(entry))();
  if (!plugin || plugin->version != kRendererPluginVersion) {
    throw RendererLoadError("cannot load the renderer: " + path + " has plugin version " +
                            std::to_string(plugin ? plugin->version : 0) + ", this pera needs " +
                            std::to_string(kRendererPluginVersion) +
                            " (rebuild or reinstall it with this pera)");
  }
  return *plugin;
}

const RendererPlugin& renderer() {
  static std::mutex mutex;
  static const RendererPlugin* loaded = nullptr;
  std::lock_guard lock(mutex);
  if (!loaded) {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) throw RendererLoadError("cannot load the renderer: /proc/self/exe: " + ec.message());
    loaded = &load_renderer_plugin(renderer_plugin_candidates(exe.string()));
  }
  return *loaded;
}

}  // namespace pera::render
