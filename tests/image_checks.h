#pragma once
// Checks of drawn output for the figures and report tests: a PNG decoded with libpng (not just
// its signature), an SVG parsed by expat, and the external tools the checks run.
#include <expat.h>
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace dynlift::testing {

/// A decoded image, 8-bit RGBA.
struct Image {
  bool ok = false;
  std::string error;
  int width = 0, height = 0;
  std::vector<unsigned char> rgba;

  /// Number of distinct colours (capped): a blank or single-colour image has 1.
  int distinctColours(int cap = 4096) const {
    std::set<unsigned> c;
    for (std::size_t i = 0; i + 3 < rgba.size() && static_cast<int>(c.size()) < cap; i += 4)
      c.insert(unsigned(rgba[i]) << 16 | unsigned(rgba[i + 1]) << 8 | rgba[i + 2]);
    return static_cast<int>(c.size());
  }
  /// Fraction of pixels that are strongly coloured (not white, grey or black): plotted curves
  /// and filled areas, where text and rules are grey.
  double colouredFraction() const {
    std::size_t n = 0;
    for (std::size_t i = 0; i + 3 < rgba.size(); i += 4) {
      const int r = rgba[i], g = rgba[i + 1], b = rgba[i + 2];
      const int hi = std::max(r, std::max(g, b)), lo = std::min(r, std::min(g, b));
      n += hi - lo > 60;
    }
    return rgba.empty() ? 0.0 : double(n) / double(rgba.size() / 4);
  }
};

/// Decodes a PNG file completely with libpng (every row, so a truncated file fails).
inline Image decodePng(const std::string& path) {
  Image img;
  png_image p;
  std::memset(&p, 0, sizeof p);
  p.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&p, path.c_str())) {
    img.error = p.message;
    return img;
  }
  p.format = PNG_FORMAT_RGBA;
  img.width = static_cast<int>(p.width);
  img.height = static_cast<int>(p.height);
  img.rgba.resize(PNG_IMAGE_SIZE(p));
  if (!png_image_finish_read(&p, nullptr, img.rgba.data(), 0, nullptr)) {
    img.error = p.message;
    png_image_free(&p);
    return img;
  }
  img.ok = true;
  return img;
}

/// Result of parsing an XML document.
struct XmlCheck {
  bool well_formed = false;
  std::string error;
  std::string root;  ///< name of the root element
  std::vector<std::string> hrefs;  ///< every href / xlink:href / src attribute value
};

inline XmlCheck parseXml(const std::string& text) {
  XmlCheck r;
  XML_Parser parser = XML_ParserCreate("UTF-8");
  XML_SetUserData(parser, &r);
  XML_SetStartElementHandler(parser, [](void* data, const XML_Char* name, const XML_Char** atts) {
    auto* x = static_cast<XmlCheck*>(data);
    if (x->root.empty()) x->root = name;
    for (int i = 0; atts[i]; i += 2) {
      const std::string a = atts[i];
      if (a == "href" || a == "xlink:href" || a == "src") x->hrefs.push_back(atts[i + 1]);
    }
  });
  if (XML_Parse(parser, text.data(), static_cast<int>(text.size()), 1) == XML_STATUS_ERROR) {
    r.error = std::string(XML_ErrorString(XML_GetErrorCode(parser))) + " at line " +
              std::to_string(XML_GetCurrentLineNumber(parser));
  } else {
    r.well_formed = true;
  }
  XML_ParserFree(parser);
  return r;
}

/// The first of `names` found on PATH (or as an absolute path), or "".
inline std::string findProgram(const std::vector<std::string>& names) {
  for (const std::string& n : names) {
    if (n.find('/') != std::string::npos) {
      if (std::FILE* f = std::fopen(n.c_str(), "rb")) {
        std::fclose(f);
        return n;
      }
      continue;
    }
    const std::string cmd = "command -v " + n + " 2>/dev/null";
    if (std::FILE* p = popen(cmd.c_str(), "r")) {
      char buf[512] = {0};
      const bool got = std::fgets(buf, sizeof buf, p) != nullptr;
      pclose(p);
      if (got) {
        std::string s = buf;
        while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
        if (!s.empty()) return s;
      }
    }
  }
  return "";
}

}  // namespace dynlift::testing
