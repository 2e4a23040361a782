#include "verify/serve/embedded_assets.h"

#include <map>

namespace dynlift {

std::string contentTypeFor(const std::string& name) {
  static const std::map<std::string, std::string> by_extension = {
      {"html", "text/html; charset=utf-8"},  {"js", "application/javascript; charset=utf-8"},
      {"css", "text/css; charset=utf-8"},    {"json", "application/json; charset=utf-8"},
      {"svg", "image/svg+xml"},              {"png", "image/png"},
      {"txt", "text/plain; charset=utf-8"}};
  const std::size_t dot = name.rfind('.');
  if (dot == std::string::npos) return "application/octet-stream";
  const auto it = by_extension.find(name.substr(dot + 1));
  return it == by_extension.end() ? "application/octet-stream" : it->second;
}

const EmbeddedAsset* findAsset(const std::string& name) {
  static const std::map<std::string, EmbeddedAsset> assets = [] {
    std::map<std::string, EmbeddedAsset> m;
    for (const auto& [n, bytes] : embeddedAssetBytes()) m[n] = EmbeddedAsset{n, contentTypeFor(n), bytes};
    return m;
  }();
  const auto it = assets.find(name);
  return it == assets.end() ? nullptr : &it->second;
}

}  // namespace dynlift
