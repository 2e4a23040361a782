#include "verify/report/report.h"

#include "verify/studies/design_judge.h"

#include "verify/output/robustness_report.h"

#include "verify/report/exercises.h"
#include "verify/report/glossary.h"
#include "verify/report/lift_animation.h"
#include "verify/report/sweep_figures.h"
#include "verify/studies/sweep.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <sstream>
#include <thread>

#include "model/cam_curve.h"
#include "solver/forward/forward_claims.h"
#include "verify/output/forward_report.h"
#include "verify/output/design_report.h"
#include "verify/output/json_output.h"
#include "verify/output/simulate_report.h"
#include "verify/output/verify_report.h"

namespace fs = std::filesystem;

namespace dynlift {
namespace {

std::string num(double v, const char* f = "%.6g") {
  if (std::isnan(v)) return "n/a";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string vec(const Vec2& v, const char* f = "%.6g") { return "(" + num(v.x(), f) + ", " + num(v.y(), f) + ")"; }

std::string base64(const std::string& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((in.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const unsigned n = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8 | (unsigned char)in[i + 2];
    out += t[n >> 18];
    out += t[(n >> 12) & 63];
    out += t[(n >> 6) & 63];
    out += t[n & 63];
  }
  if (i + 1 == in.size()) {
    const unsigned n = (unsigned char)in[i] << 16;
    out += t[n >> 18];
    out += t[(n >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const unsigned n = (unsigned char)in[i] << 16 | (unsigned char)in[i + 1] << 8;
    out += t[n >> 18];
    out += t[(n >> 12) & 63];
    out += t[(n >> 6) & 63];
    out += '=';
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// One text, two documents. Text uses a tiny markup: `_{..}` subscript, `^{..}` superscript,
// `**..**` bold, backticks for code. HTML gets tags; Markdown gets the plain symbol spelling,
// escaped (an m_all would otherwise start italics).

std::string htmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string inlineHtml(const std::string& s) {
  std::string o;
  bool bold = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '`') {
      const std::size_t e = s.find('`', i + 1);
      if (e != std::string::npos) {
        o += "<code>" + htmlEscape(s.substr(i + 1, e - i - 1)) + "</code>";
        i = e;
        continue;
      }
    }
    if ((s[i] == '_' || s[i] == '^') && i + 1 < s.size() && s[i + 1] == '{') {
      const std::size_t e = s.find('}', i + 2);
      if (e != std::string::npos) {
        const char* tag = s[i] == '_' ? "sub" : "sup";
        o += std::string("<") + tag + ">" + htmlEscape(s.substr(i + 2, e - i - 2)) + "</" + tag + ">";
        i = e;
        continue;
      }
    }
    if (s.compare(i, 2, "**") == 0) {
      o += bold ? "</b>" : "<b>";
      bold = !bold;
      ++i;
      continue;
    }
    o += htmlEscape(std::string(1, s[i]));
  }
  if (bold) o += "</b>";
  return o;
}

std::string plain(const std::string& s) {
  std::string o;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if ((s[i] == '_' || s[i] == '^') && i + 1 < s.size() && s[i + 1] == '{') {
      const std::size_t e = s.find('}', i + 2);
      if (e != std::string::npos) {
        o += s[i];
        o += s.substr(i + 2, e - i - 2);
        i = e;
        continue;
      }
    }
    o += s[i];
  }
  return o;
}

std::string inlineMd(const std::string& s) {
  std::string o;
  const std::string p = plain(s);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (p[i] == '`') {
      const std::size_t e = p.find('`', i + 1);
      if (e != std::string::npos) {
        o += p.substr(i, e - i + 1);
        i = e;
        continue;
      }
    }
    if (p.compare(i, 2, "**") == 0) {
      o += "**";
      ++i;
      continue;
    }
    const char c = p[i];
    if (c == '_' || c == '*' || c == '|' || c == '[' || c == ']' || c == '<' || c == '>' || c == '\\') o += '\\';
    o += c;
  }
  return o;
}

// Every text goes through note(), which records the subscripted symbols it uses so that a test
// can hold them against the glossary.
class Doc {
 public:
  void heading(int level, const std::string& id, const std::string& text) {
    note(text);
    html_ += "<h" + std::to_string(level) + " id=\"" + id + "\">" + inlineHtml(text) + "</h" +
             std::to_string(level) + ">\n";
    md_ += "\n" + std::string(level, '#') + " " + inlineMd(text) + "\n\n";
  }
  void p(const std::string& text, const char* cls = nullptr) {
    note(text);
    html_ += std::string("<p") + (cls ? std::string(" class=\"") + cls + "\"" : "") + ">" + inlineHtml(text) + "</p>\n";
    md_ += inlineMd(text) + "\n\n";
  }
  void formula(const std::string& text) {
    note(text);
    html_ += "<div class=\"formula\">" + inlineHtml(text) + "</div>\n";
    md_ += "    " + plain(text) + "\n\n";
  }
  void list(const std::vector<std::string>& items) {
    for (const std::string& i : items) note(i);
    html_ += "<ul>\n";
    for (const std::string& i : items) {
      html_ += "<li>" + inlineHtml(i) + "</li>\n";
      md_ += "- " + inlineMd(i) + "\n";
    }
    html_ += "</ul>\n";
    md_ += "\n";
  }
  void table(const std::vector<std::string>& head, const std::vector<std::vector<std::string>>& rows,
             const char* cls = nullptr) {
    for (const std::string& h : head) note(h);
    for (const auto& r : rows)
      for (const std::string& c : r) note(c);
    html_ += std::string("<table") + (cls ? std::string(" class=\"") + cls + "\"" : "") + "><thead><tr>";
    for (const std::string& h : head) html_ += "<th>" + inlineHtml(h) + "</th>";
    html_ += "</tr></thead><tbody>\n";
    md_ += "|";
    for (const std::string& h : head) md_ += " " + inlineMd(h) + " |";
    md_ += "\n|";
    for (std::size_t i = 0; i < head.size(); ++i) md_ += i ? " ---: |" : " --- |";
    md_ += "\n";
    for (const auto& r : rows) {
      html_ += "<tr>";
      md_ += "|";
      for (std::size_t i = 0; i < r.size(); ++i) {
        const bool bad = r[i].rfind("FAIL", 0) == 0;
        html_ += std::string(bad ? "<td class=\"bad\">" : "<td>") + inlineHtml(r[i]) + "</td>";
        md_ += " " + inlineMd(r[i]) + " |";
      }
      html_ += "</tr>\n";
      md_ += "\n";
    }
    html_ += "</tbody></table>\n";
    md_ += "\n";
  }
  void figure(const std::string& id, const std::string& title, const std::string& caption, const std::string& svg,
              const std::string& md_path, const std::string& files) {
    note(title);
    note(caption);
    html_ += "<figure id=\"" + id + "\"><img alt=\"" + htmlEscape(title) + "\" src=\"data:image/svg+xml;base64," +
             base64(svg) + "\"><figcaption><b>" + inlineHtml(title) + ".</b> " + inlineHtml(caption) +
             " <span class=\"files\">Files: " + htmlEscape(files) + "</span></figcaption></figure>\n";
    md_ += "![" + inlineMd(title) + "](" + md_path + ")\n\n*" + inlineMd(title) + ".* " + inlineMd(caption) +
           " Files: " + inlineMd(files) + "\n\n";
  }
  // A block that folds away in HTML (<details>); in Markdown its content stays, under a bold line.
  void beginDetails(const std::string& summary) {
    note(summary);
    html_ += "<details><summary>" + inlineHtml(summary) + "</summary>\n";
    md_ += "**" + inlineMd(summary) + "**\n\n";
  }
  void endDetails() { html_ += "</details>\n"; }
  // A boxed block: a title and a list.
  void box(const std::string& id, const std::string& title, const std::vector<std::string>& items) {
    note(title);
    html_ += "<aside class=\"keyideas\" id=\"" + id + "\"><h2>" + inlineHtml(title) + "</h2>\n";
    md_ += "\n> **" + inlineMd(title) + "**\n>\n";
    for (const std::string& i : items) {
      note(i);
      html_ += "<p>" + inlineHtml(i) + "</p>\n";
      md_ += "> " + inlineMd(i) + "\n>\n";
    }
    html_ += "</aside>\n";
    md_ += "\n";
  }
  void rawHtml(const std::string& h) { html_ += h; }
  const std::string& html() const { return html_; }
  const std::string& md() const { return md_; }
  const std::set<std::string>& symbols() const { return symbols_; }

 private:
  void note(const std::string& text) {
    for (const std::string& sym : collectSymbols(text)) symbols_.insert(sym);
  }
  std::string html_, md_;
  std::set<std::string> symbols_;
};

// ---------------------------------------------------------------------------------------------
// Verdicts

const DesignMode kModeList[] = {DesignMode::paper, DesignMode::printed, DesignMode::exact};

const Check* findCheck(const Verification& v, const std::string& id) {
  for (const Check& c : v.checks)
    if (c.id == id) return &c;
  return nullptr;
}

// The scale a check's residual is relative to: |closed form| unless the quantity is meant to
// vanish, when the check names its own scale (recovered from residual = |sim − cf| / scale).
std::string residualBase(const Check& c) {
  const double diff = std::abs(c.simulated - c.closed_form);
  if (c.residual > 0 && diff > 0) {
    const double scale = diff / c.residual;
    if (std::abs(scale - std::abs(c.closed_form)) <= 1e-9 * std::max(scale, 1e-300))
      return "relative to |closed form| = " + num(std::abs(c.closed_form), "%.4g");
    if (std::abs(scale - 1) <= 1e-12) return "(absolute)";
    return "relative to the scale " + num(scale, "%.4g");
  }
  return c.closed_form != 0 ? "relative to |closed form| = " + num(std::abs(c.closed_form), "%.4g") : "(absolute)";
}

std::string verdict(const Check& c) {
  if (c.kind == CheckKind::approximation)
    return "approximation: off by " + num(c.residual, "%.2g") + " " + residualBase(c);
  return std::string(c.pass ? "identity holds" : "FAIL") + ": residual " + num(c.residual, "%.1e") + " " +
         residualBase(c) + " (tol. " + num(c.tolerance, "%.0e") + ")";
}

// One line per equation for the learner: identities and their largest residual, approximations
// and their size, over every feasible mode.
std::string checkSummary(const Study& st, const std::vector<std::string>& ids) {
  int identities = 0, approximations = 0, failed = 0;
  double worst_identity = 0, worst_approx = 0;
  std::string approx_base;
  for (DesignMode m : kModeList) {
    const auto& run = st.run(m);
    if (!run.verification) continue;
    for (const std::string& id : ids) {
      const Check* c = findCheck(*run.verification, id);
      if (!c) continue;
      if (c->kind == CheckKind::identity) {
        ++identities;
        failed += !c->pass;
        worst_identity = std::max(worst_identity, c->residual);
      } else {
        ++approximations;
        if (c->residual >= worst_approx) {
          worst_approx = c->residual;
          approx_base = residualBase(*c) + " (mode " + toString(m) + ")";
        }
      }
    }
  }
  std::string out;
  if (identities)
    out += failed ? std::to_string(failed) + " of " + std::to_string(identities) + " identity checks FAIL"
                  : std::to_string(identities) + (identities == 1 ? " identity check holds" : " identity checks hold") +
                        ", the largest residual " +
                        num(worst_identity, "%.1e");
  if (approximations)
    out += (out.empty() ? "" : "; ") + std::to_string(approximations) + " approximation" +
           (approximations > 1 ? "s" : "") + ", at most " + num(worst_approx, "%.2g") + " " + approx_base;
  return out.empty() ? "no check" : out;
}


// One row per check id: the quantity, then each mode's verdict.
std::vector<std::vector<std::string>> checkRows(const Study& st, const std::vector<std::string>& ids) {
  std::vector<std::vector<std::string>> rows;
  for (const std::string& id : ids) {
    std::vector<std::string> r;
    std::string what;
    for (DesignMode m : kModeList) {
      const auto& run = st.run(m);
      if (!run.verification) {
        r.push_back("infeasible");
        continue;
      }
      const Check* c = findCheck(*run.verification, id);
      if (!c) {
        r.push_back("-");
        continue;
      }
      if (what.empty()) what = c->quantity;
      r.push_back(verdict(*c));
    }
    r.insert(r.begin(), what.empty() ? id : what);
    rows.push_back(r);
  }
  return rows;
}

// A quantity of the design in every mode.
struct Quantity {
  std::string symbol, unit;
  std::function<std::string(const Verification&)> value;
};

std::vector<std::vector<std::string>> quantityRows(const Study& st, const std::vector<Quantity>& qs) {
  std::vector<std::vector<std::string>> rows;
  for (const Quantity& q : qs) {
    std::vector<std::string> r = {q.symbol};
    for (DesignMode m : kModeList) {
      const auto& run = st.run(m);
      r.push_back(run.verification ? q.value(*run.verification) : "infeasible");
    }
    r.push_back(q.unit);
    rows.push_back(r);
  }
  return rows;
}

struct Equation {
  std::string number, title, formula, explanation;
  std::vector<std::string> symbols;
  std::vector<Quantity> quantities;
  std::vector<std::string> checks;
};

// The derivation of an equation, step by step (empty when the equation is a definition).
std::vector<std::string> derivation(const std::string& number) {
  if (number == "1")
    return {"Step 1. After the impact the whole body turns about B as one rigid body with inertia I_{allB}: its "
            "kinetic energy is L_{B}^{2} / (2 I_{allB}).",
            "Step 2. Turning from θ_{A} = φ_{A} to upright raises A from |r_{AB}| cos φ_{A} to |r_{AB}|: the "
            "potential energy grows by m_{all} g |r_{AB}| (1 − cos φ_{A}).",
            "Step 3. The separatrix (the one motion that arrives at upright with zero speed) spends all kinetic "
            "energy on that rise: L_{B}^{2} / (2 I_{allB}) = m_{all} g |r_{AB}| (1 − cos φ_{A}).",
            "Step 4. Solve for L_{B}: eq. (1). The parallel-axis theorem gives I_{allB} = I_{all} + m_{all} |r_{AB}|^{2}."};
  if (number == "3")
    return {"Step 1. Take moments about A, the CoM of robot and box at the impact. Before: the box rests, so "
            "L_{A}(pre) = I_{rob} *ω_{rob} + r_{AD} × m_{rob} v_{rob}.",
            "Step 2. The torso moves along l_{3} ∥ l_{1}: v_{rob} = *v_{robz} (cos φ, sin φ). A is the CoM, so "
            "m_{rob} r_{AD} = −m_{obj} r_{AC}, and r_{AC} × (cos φ, sin φ) = (C − A) · *x = r_{ACx}: "
            "r_{AD} × m_{rob} v_{rob} = −m_{obj} r_{ACx} *v_{robz}.",
            "Step 3. After the plastic impact the body moves as one: L_{A}(post) = I_{all} *ω_{all} (about its own "
            "CoM translation adds nothing).",
            "Step 4. No external impulse (free grasp): L_{A}(pre) = L_{A}(post) gives I_{rob} *ω_{rob} − m_{obj} "
            "r_{ACx} *v_{robz} = I_{all} *ω_{all}, which is eq. (3)."};
  if (number == "6")
    return {"Step 1. F lies on l_{2} and on the line BE ⟂ l_{1}, so |r_{BF}| is the distance from B to l_{2}.",
            "Step 2. l_{1} and l_{2} are parallel, through C and through A; the gap between them is the component "
            "of C − A across l_{1}: r_{ACx} = (C − A) · *x.",
            "Step 3. B, F and E are on one line: |r_{BF}| = |r_{BE}| − |r_{FE}| with |r_{FE}| = r_{ACx}. The paper "
            "prints |r_{AC}|, the same only when AC ⟂ l_{1}."};
  if (number == "7")
    return {"Step 1. After the impact A moves with velocity *v_{allz} along l_{1} (and, unless φ = φ*, some across "
            "it) while the body turns at *ω_{all}.",
            "Step 2. Moment about B of the translation along l_{1}: its lever arm is the distance from B to the line "
            "through A along l_{1}, which is l_{2}: |r_{BF}| m_{all} *v_{allz}.",
            "Step 3. Add the spin about the CoM, I_{all} *ω_{all}, and drop the velocity across l_{1} (simplification "
            "3): eq. (7)."};
  if (number == "8")
    return {"Step 1. Eq. (4): *v_{allz} = |r_{BF}| *ω_{all}.",
            "Step 2. Put it into (7): L_{B} = |r_{BF}|^{2} m_{all} *ω_{all} + I_{all} *ω_{all}.",
            "Step 3. Solve: *ω_{all} = L_{B} / (|r_{BF}|^{2} m_{all} + I_{all}). At φ*, |r_{BF}| = |r_{AB}| and the "
            "denominator is I_{allB}."};
  if (number == "9")
    return {"The modified constant velocity cam curve, T = t/t_{f} ∈ [0, 1], with A_{m} = 16π^{2}/(5π+4), "
            "V_{m} = 8π/(5π+4):",
            "0 ≤ T ≤ 1/16:  S_{c} = (A_{m}/8π)(T − sin(8πT)/8π),  V_{c} = (A_{m}/8π)(1 − cos 8πT),  A_{c} = A_{m} sin 8πT",
            "1/16 ≤ T ≤ 1/4, u = T − 1/16:  S_{c} = (A_{m}/8π)(1/16 − 1/8π) + (A_{m}/8π) u + (9A_{m}/64π^{2})(1 − "
            "cos(8πu/3)),  V_{c} = A_{m}/8π + (3A_{m}/8π) sin(8πu/3),  A_{c} = A_{m} cos(8πu/3)",
            "1/4 ≤ T ≤ 3/4:  S_{c} = V_{m} T − (3π − 4)/(2(5π + 4)),  V_{c} = V_{m},  A_{c} = 0",
            "3/4 < T ≤ 1:  S_{c}(T) = 1 − S_{c}(1 − T),  V_{c}(T) = V_{c}(1 − T),  A_{c}(T) = −A_{c}(1 − T)"};
  if (number == "13")
    return {"The paper writes the pre-impact torso velocity in Σ* (along and across l_{1}) and turns it into Σ with "
            "V_{rob} = Rot(φ) *V_{rob}, *V_{rob} = [*v_{robx}, *v_{robz}, *ω_{rob}] = [0, *v_{robz}, *ω_{rob}]:",
            "Rot(φ) = [ sin φ   cos φ   0 ;  −cos φ   sin φ   0 ;  0   0   1 ]   (columns *x, *z and the rotation "
            "axis), so (v_{x}, v_{z}) = *v_{robz} (cos φ, sin φ) and ω = *ω_{rob}."};
  return {};
}

std::vector<Equation> equations() {
  using V = const Verification&;
  auto d = [](double (*f)(const Design&)) { return [f](V v) { return num(f(v.design)); }; };
  std::vector<Equation> e;
  e.push_back({"1", "angular momentum that brings the pendulum exactly to upright",
               "L_{B} = √(2 I_{allB} m_{all} g |r_{AB}| (1 − cos φ_{A})),   I_{allB} = I_{all} + m_{all} |r_{AB}|^{2}",
               "After the impact robot and box turn about B as one rigid body, an inverted pendulum. Energy "
               "conservation from θ_{A} = φ_{A} to upright gives the separatrix: with exactly L_{B} the body creeps to "
               "upright; more crosses it, less falls back. dynlift measures I_{allB} on Simbody's model and finds the "
               "critical momentum by integrating the pendulum with CVODE (a bracket proven by run outcomes, narrowed by regula falsi), without using (1).",
               {"m_{all} = m_{rob} + m_{obj}: total mass", "A = (m_{rob} D + m_{obj} C)/m_{all}: whole-system CoM",
                "I_{all}: inertia of robot + box about A", "|r_{AB}|: distance B–A",
                "φ_{A}: angle of BA from the vertical at the impact", "g: gravity"},
               {{"m_{all}", "kg", d([](const Design& x) { return x.m_all; })},
                {"A", "m", [](V v) { return vec(v.design.A); }},
                {"|r_{AB}|", "m", d([](const Design& x) { return x.r_AB; })},
                {"φ_{A}", "deg", d([](const Design& x) { return radToDeg(x.phi_A); })},
                {"I_{all}", "kg m^{2}", d([](const Design& x) { return x.I_all; })},
                {"I_{allB}", "kg m^{2}", d([](const Design& x) { return x.I_allB; })},
                {"L_{B}", "kg m^{2}/s", d([](const Design& x) { return x.L_B; })},
                {"critical L_{B} found by CVODE", "kg m^{2}/s", [](V v) { return num(v.critical.critical_L_B, "%.10g"); }},
                {"L_{B}(pre) the impact delivers (Simbody)", "kg m^{2}/s",
                 [](V v) { return num(v.pinned_impact.L_B_pre); }}},
               {"mass.m_all", "mass.I_all", "mass.I_allB", "eq1.critical_L_B", "eq1.L_B_pre",
                "pendulum.cvode_vs_simbody"}});
  e.push_back({"2", "angular momentum about A through the impact",
               "I_{rob} ω_{rob} + r_{AD} × m_{rob} v_{rob} + r_{AC} × m_{obj} v_{obj} (pre)  =  same (post)",
               "No external impulse acts during a free grasp, so the angular momentum about the fixed point A is "
               "conserved (the paper lost the pre/post marks; this is the reading that makes it true).",
               {"ω_{rob}, v_{rob}: torso angular velocity and CoM velocity", "v_{obj}: box velocity (0 before)",
                "×: planar cross product a × b = a_{x} b_{z} − a_{z} b_{x}"},
               {{"L_{A} before the impact (Simbody)", "kg m^{2}/s", [](V v) { return num(v.free_impact.angular_momentum_A_pre); }},
                {"L_{A} after the impact (Simbody)", "kg m^{2}/s", [](V v) { return num(v.free_impact.angular_momentum_A_post); }}},
               {"free.angular_momentum_A", "free.linear_momentum_x", "free.linear_momentum_z"}});
  e.push_back({"3", "the pre-impact torso rotation",
               "*ω_{rob}(pre) = (I_{all} *ω_{all}(post) + r_{ACx} m_{obj} *v_{robz}(pre)) / I_{rob}",
               "Eq. (2) with the box at rest, no torso motion across the lifting line and one body after the impact. "
               "It fixes how fast the torso must pitch back when it hits the box.",
               {"r_{ACx}: *x component of C − A (signed)", "*v_{robz}(pre): torso speed along l_{1} before the impact",
                "*ω_{all}(post): angular velocity after the impact"},
               {{"r_{ACx}", "m", d([](const Design& x) { return x.r_ACx; })},
                {"*ω_{rob}(pre)", "rad/s", d([](const Design& x) { return x.omega_rob_pre; })}},
               {"eq3.L_A_post"}});
  e.push_back({"4", "the centre of percussion at the foot",
               "*v_{allz}·B = *v_{allz} − |r_{BF}| *ω_{all} = 0",
               "The body point at B must not move through the impact: the impulse's translation and rotation "
               "cancel there. Eq. (4) zeroes only the velocity along l_{1}; the component across l_{1} vanishes "
               "only at φ* (simplification 3), so dynlift also measures the full foot velocity (free impact) and "
               "the foot impulse (pinned impact).",
               {"*v_{allz}: velocity of A along l_{1} after the impact", "|r_{BF}|: eq. (6)"},
               {{"*v_{allz}(post)", "m/s", d([](const Design& x) { return x.v_allz_post; })},
                {"|v_{B}|, free impact (Simbody)", "m/s", [](V v) { return num(v.free_impact.v_B.norm(), "%.4g"); }},
                {"|J_{B}|, pinned impact (Simbody)", "N s", [](V v) { return num(v.pinned_impact.foot_impulse.norm(), "%.4g"); }}},
               {"eq4.v_allz", "copn.foot_velocity", "copn.foot_impulse", "pinned.v_B", "free.v_allx"}});
  e.push_back({"5", "distance from B to the lifting line",
               "|r_{BE}| = |−x_{c} tan φ + z_{c}| / √(tan^{2} φ + 1) = |x_{c} sin φ − z_{c} cos φ|",
               "E is the foot of the perpendicular from B to l_{1}. The printed form breaks at φ = 90°; dynlift "
               "evaluates the right-hand form, the same number everywhere else.",
               {"C = (x_{c}, z_{c}): box CoM = grasp point", "φ: direction of l_{1} from +x, counter-clockwise"},
               {{"φ", "deg", d([](const Design& x) { return x.lift_angle_deg; })},
                {"|r_{BE}|", "m", d([](const Design& x) { return x.r_BE; })}},
               {"eq5.r_BE"}});
  e.push_back({"6", "the lever arm of the CoPn condition",
               "|r_{BF}| = |r_{BE}| − |r_{FE}|,   printed: |r_{FE}| = |r_{AC}|;   mode paper: |r_{FE}| = r_{ACx}",
               "F is where BE crosses l_{2}, the line through A parallel to l_{1}. The gap between l_{1} and l_{2} is "
               "r_{ACx}, not |r_{AC}|: they agree only when AC ⟂ l_{1} (simplification 1). Mode paper reads (6) "
               "with r_{ACx}, exactly the distance from B to l_{2}; mode printed keeps the letter; mode exact uses "
               "|AB| (there l_{1} ⟂ BA).",
               {"|r_{AC}|: distance A–C", "r_{ACx}: the *x component of C − A"},
               {{"|r_{AC}|", "m", d([](const Design& x) { return x.r_AC; })},
                {"|r_{BF}| (this mode)", "m", d([](const Design& x) { return x.r_BF; })},
                {"distance B to l_{2} (exact)", "m", d([](const Design& x) { return x.r_BF_exact; })}},
               {"eq6.r_BF"}});
  e.push_back({"7", "angular momentum about B after the impact",
               "L_{B} = |r_{BF}| m_{all} *v_{allz} + I_{all} *ω_{all}",
               "The body's momentum about B after the impact must be the L_{B} of (1).",
               {"*v_{allz}, *ω_{all}: post-impact velocity along l_{1} and angular velocity"},
               {{"L_{B} after a free impact (Simbody)", "kg m^{2}/s", [](V v) { return num(v.free_impact.L_B_post); }}},
               {"eq7.L_B"}});
  e.push_back({"8", "the post-impact angular velocity",
               "*ω_{all} = L_{B} / (|r_{BF}|^{2} m_{all} + I_{all})", "(4) and (7) together.",
               {"|r_{BF}|: eq. (6)"},
               {{"*ω_{all}(post)", "rad/s", d([](const Design& x) { return x.omega_all_post; })},
                {"ω after a free impact (Simbody)", "rad/s", [](V v) { return num(v.free_impact.omega); }}},
               {"eq8.omega_all"}});
  e.push_back({"9", "the torso trajectory along the cam curve",
               "s(t) = α S_{c}(t/t_{f}),   q(t) = β S_{c}(t/t_{f})",
               "The torso CoM runs from D_{0} along l_{3} (parallel to l_{1}) and turns by q(t), on the modified "
               "constant velocity cam curve (Fig. 13). dynlift samples the trajectory it builds and checks it "
               "against (12)–(14).",
               {"s: path length from D_{0}", "q: torso rotation since t = 0 (counter-clockwise)",
                "S_{c}: cam displacement", "t_{f}: finish time of the cam curve"},
               {{"D_{0}", "m", [](V v) { return vec(v.design.D0); }}, {"D", "m", [](V v) { return vec(v.design.D); }}},
               {"eq12.path_length"}});
  e.push_back({"10", "torso velocities", "v(t) = (α/t_{f}) V_{c}(t/t_{f}),   ω(t) = (β/t_{f}) V_{c}(t/t_{f})",
               "The derivatives of (9); checked at (13) and (14).", {"V_{c} = d S_{c} / d T"}, {}, {}});
  e.push_back({"11", "the impact at half the finish time",
               "v(t_{f}/2) = *v_{robz},   ω(t_{f}/2) = *ω_{rob}",
               "The impact happens at T = 1/2, mid constant-velocity section (zero acceleration); checked at (13) and (14).",
               {"S_{c}(1/2) = 1/2, V_{c}(1/2) = V_{m} = 8π/(5π+4)"},
               {{"S_{c}(1/2)", "1", d([](const Design& x) { return x.S_c_half; })},
                {"V_{c}(1/2)", "1", d([](const Design& x) { return x.V_c_half; })},
                {"t_{f}", "s", d([](const Design& x) { return x.finish_time; })}},
               {}});
  e.push_back({"12", "the path's scale", "α = |r_{D0D}| / S_{c}(1/2)", "",
               {"|r_{D0D}|: distance from D_{0} to D"},
               {{"|r_{D0D}|", "m", d([](const Design& x) { return x.path_length; })},
                {"α", "m", d([](const Design& x) { return x.alpha; })}},
               {"eq12.path_length"}});
  e.push_back({"13", "the pre-impact torso speed", "*v_{robz} = |r_{D0D}| V_{c}(1/2) / (t_{f} S_{c}(1/2))",
               "Given t_{f} (modes paper, printed); the exact design turns it around and takes t_{f} from linear "
               "momentum, m_{rob} *v_{robz} = m_{all} *v_{allz} (simplification 2).",
               {"t_{f}: finish time (assumed: the paper gives none)"},
               {{"*v_{robz}(pre)", "m/s", d([](const Design& x) { return x.v_robz_pre; })},
                {"V_{rob}(pre) in Σ, (v_{x}, v_{z})", "m/s", [](V v) { return vec(v.design.V_rob_pre.head<2>()); }},
                {"t_{f}* (momentum-consistent)", "s", d([](const Design& x) { return x.finish_time_consistent; })}},
               {"eq13.v_robz", "finish_time"}});
  e.push_back({"14", "the torso's total rotation", "β = *ω_{rob} t_{f} / V_{c}(1/2)", "", {},
               {{"β", "rad", d([](const Design& x) { return x.beta; })},
                {"β", "deg", d([](const Design& x) { return radToDeg(x.beta); })}},
               {"eq14.omega_rob"}});
  return e;
}

// ---------------------------------------------------------------------------------------------
// The scenario table

struct Input {
  const char* key;
  const char* symbol;
  const char* unit;
  const char* source;
  std::function<std::string(const Scenario&)> value;
};

std::vector<Input> inputs() {
  using S = const Scenario&;
  return {
      {"world.gravity", "g", "m/s^{2}", "standard gravity (the paper gives none)", [](S s) { return num(s.world.gravity); }},
      {"robot.mass", "m_{rob}", "kg", "paper, Sec. V (HRP-2)", [](S s) { return num(s.robot.mass); }},
      {"robot.inertia", "I_{rob}", "kg m^{2}", "assumed (the paper gives none)", [](S s) { return num(s.robot.inertia); }},
      {"robot.heel, robot.toe", "S_{h}, S_{t}", "m", "public HRP-2 specifications (foot 0.2172 m)",
       [](S s) { return num(s.robot.heel) + ", " + num(s.robot.toe); }},
      {"robot.mu_foot", "μ_{foot}", "1", "assumed (the paper gives none)", [](S s) { return num(s.robot.mu_foot); }},
      {"object.mass", "m_{obj}", "kg", "paper, Sec. IV and V", [](S s) { return num(s.object.mass); }},
      {"object.inertia", "I_{obj}", "kg m^{2}", "paper's point-mass assumption (Sec. II-A)", [](S s) { return num(s.object.inertia); }},
      {"object.grasp", "C = (x_{c}, z_{c})", "m", "paper, Sec. IV", [](S s) { return vec(s.object.grasp); }},
      {"object.base_length", "d_{obj}", "m", "paper, Sec. IV", [](S s) { return num(s.object.base_length); }},
      {"object.com_from_edge", "x_{obj}", "m", "paper, Sec. IV", [](S s) { return num(s.object.com_from_edge); }},
      {"object.handle", "(x_{h}, z_{h})", "m", "z_{h}: paper, Sec. IV; x_{h}: assumed (the paper gives only z_{h})", [](S s) { return vec(s.object.handle); }},
      {"object.mu", "μ_{obj}", "1", "paper, Sec. IV", [](S s) { return num(s.object.mu); }},
      {"impact.torso_com", "D", "m", "assumed (the paper gives none)", [](S s) { return vec(s.impact.torso_com); }},
      {"impact.torso_pitch_deg", "torso lean at impact", "deg", "assumed", [](S s) { return num(s.impact.torso_pitch_deg); }},
      {"impact.lift_angle_deg", "φ", "deg", "assumed (the paper gives none)", [](S s) { return num(s.impact.lift_angle_deg); }},
      {"preliminary.path_length", "|r_{D0D}|", "m", "assumed (the paper gives none)", [](S s) { return num(s.preliminary.path_length); }},
      {"preliminary.finish_time", "t_{f}", "s", "assumed (the paper gives none)", [](S s) { return num(s.preliminary.finish_time); }},
      {"legs.shank_length, thigh_length", "leg links", "m", "public HRP-2 specifications",
       [](S s) { return num(s.legs.shank_length) + ", " + num(s.legs.thigh_length); }},
      {"arms.upper_arm_length, forearm_length", "arm links", "m", "public HRP-2 specifications",
       [](S s) { return num(s.arms.upper_arm_length) + ", " + num(s.arms.forearm_length); }},
      {"legs.*_mass, arms.*_mass", "limb masses (feet, shanks, thighs, upper arms, forearms)", "kg",
       "estimates (the paper gives none)",
       [](S s) {
         return num(s.legs.foot_mass) + ", " + num(s.legs.shank_mass) + ", " + num(s.legs.thigh_mass) + ", " +
                num(s.arms.upper_arm_mass) + ", " + num(s.arms.forearm_mass);
       }},
      {"torso.inertia", "torso inertia (articulated model)", "kg m^{2}",
       "estimate; smaller than I_{rob} because I_{rob} is the whole robot lumped at D (reduced model), while the "
       "articulated model's limbs carry their own inertia", [](S s) { return num(s.torso.inertia); }},
  };
}

// ---------------------------------------------------------------------------------------------

std::string modeSummary(const Study::ModeRun& r) {
  if (!r.verification) return "infeasible: " + r.error;
  const Verification& v = *r.verification;
  return std::string(toString(v.pendulum.outcome)) + ", |J_{B}| = " + num(v.pinned_impact.foot_impulse.norm(), "%.3g") + " N s";
}

void writeScenarioSection(Doc& doc, const Study& st, const RunDescription& run) {
  const Scenario def = loadScenario("");
  doc.heading(2, "scenario", "2. The scenario");
  std::string origin = "Scenario: " + run.scenario_origin;
  if (!run.overrides.empty()) {
    origin += ", with";
    for (const std::string& o : run.overrides) origin += " --set " + o;
  }
  doc.p(origin + ". Values the paper gives are marked with their section; values it does not give are **assumed** "
                 "or **estimates**, and every result that depends on them is this scenario's, not the paper's.");
  std::vector<std::vector<std::string>> rows;
  for (const Input& in : inputs()) {
    const std::string v = in.value(st.scenario), v0 = in.value(def);
    rows.push_back({in.symbol, v, in.unit,
                    v == v0 ? std::string(in.source) : std::string("set by this run (default ") + v0 + ")", in.key});
  }
  doc.table({"symbol", "value", "unit", "source", "scenario key"}, rows);
  doc.p("Any key can be changed for one run with `--set KEY=VALUE`. `dynlift keys` lists every scenario key with its "
        "unit, range, default and rule (the robot's links, the forward model's [contact] and [control] included), "
        "from the same schema the validator uses.");
}

void writeModelSection(Doc& doc) {
  doc.heading(2, "model", "1. The model and its conventions");
  doc.p("A humanoid that cannot lift a box by steady force (the combined CoM of robot and box is ahead of its toes) "
        "builds momentum with a preliminary motion, transfers it to the box through an impulsive grasp whose centre "
        "of percussion (CoPn) is the foot centre B, then turns with the box about B like an inverted pendulum to a "
        "static upright state. The paper lumps the robot's mass into the torso (CoM D, inertia I_{rob}) and the box "
        "into a point at the grasp C.");
  doc.list({"Frame Σ: planar and sagittal, origin at **B**, the centre of the foot on the floor; x forward towards "
            "the box, z up. Angles and angular velocities are counter-clockwise positive (x towards z): raising "
            "the upper body is positive ω. Planar cross product a × b = a_{x} b_{z} − a_{z} b_{x}.",
            "Lifting direction φ: the direction of the lifting line l_{1} through C, from +x counter-clockwise; "
            "90° < φ < 180° lifts towards the robot. Frame Σ*: *z = (cos φ, sin φ) along l_{1}, "
            "*x = (sin φ, −cos φ).",
            "θ_{A}: angle of BA from the vertical, positive with A ahead of B; φ_{A} is its value at the impact; "
            "upright is θ_{A} = 0.",
            "The printed paper lost its pre/post-impact marks; eq. (3) is read as "
            "*ω_{rob}(pre) = (I_{all} *ω_{all}(post) + r_{ACx} m_{obj} *v_{robz}(pre)) / I_{rob}, the conservation "
            "of angular momentum about A through a plastic impact.",
            "Eq. (5) is evaluated as |x_{c} sin φ − z_{c} cos φ| (the printed form divides by √(tan^{2} φ + 1) and "
            "breaks at φ = 90°).",
            "Three design modes: **paper** reads eq. (6) as |r_{BF}| = |r_{BE}| − r_{ACx} (the gap between l_{1} and "
            "l_{2}); **printed** keeps |r_{BE}| − |r_{AC}| letter for letter; **exact** makes φ and t_{f} outputs "
            "(φ* = atan2(A_{z}, A_{x}) + 90°, t_{f} from linear momentum), so the foot neither moves nor is pushed.",
            "Constraints (15) and (19) are checked on both sides (|f_{hx}|, |f_{footx}| below their friction bounds).",
            "Gravity g = 9.80665 m/s^{2} unless the scenario says otherwise (the paper gives none)."});
  doc.p("Two models measure the design. **verify** uses the paper's reduced model on Simbody: the torso (all of "
        "m_{rob}) hits the resting box, and the grasp welds them; a free impact gives the foot velocity, a "
        "pinned impact (the foot holds the body point at B) gives the foot impulse; the post-impact pendulum is "
        "integrated with SUNDIALS CVODE and cross-checked with Simbody's own integrator. **simulate** runs the "
        "whole lift on the articulated robot of the paper's Fig. 3 (legs, torso, arms, box; estimated limb "
        "masses) by inverse dynamics, with the ZMP and the margins of (15)–(20) at every millisecond.");
}

// Eq. (8) is the free body's angular velocity; with the foot held (the pendulum the robot
// performs) the floor's impulse at B keeps L_B(pre) and the body turns about B.
void writePinnedOmega(Doc& doc, const Study& st) {
  std::vector<std::vector<std::string>> rows;
  for (DesignMode m : kModeList) {
    const auto& r = st.run(m);
    if (!r.verification) {
      rows.push_back({toString(m), "infeasible", "", "", ""});
      continue;
    }
    const Verification& v = *r.verification;
    rows.push_back({toString(m), num(v.design.omega_all_post), num(v.free_impact.omega), num(v.pinned_impact.omega),
                    num(v.pinned_impact.L_B_pre / v.design.I_allB)});
  }
  doc.p("**The foot held.** Eq. (8) is measured on the free impact (nothing holds the foot). The robot's foot "
        "stays on the floor: the floor's impulse J_{B} acts at B, has no moment about B, so L_{B}(pre) is kept and "
        "the body turns about B: ω_{pin} = L_{B}(pre) / I_{allB}. That is the pendulum the robot performs (the "
        "pendulum phase starts from ω_{pin}). The two agree only when |r_{BF}| = |r_{AB}|, at φ*; elsewhere "
        "the design's *ω_{all} is not the robot's:");
  doc.table({"mode", "design *ω_{all}, eq. (8) [rad/s]", "free impact ω (Simbody) [rad/s]",
             "foot held ω_{pin} (Simbody) [rad/s]", "L_{B}(pre) / I_{allB} [rad/s]"},
            rows);
}

void writeEquationSection(Doc& doc, const Study& st) {
  doc.heading(2, "equations", "3. The design, equation by equation");
  doc.p("For each equation: what it says, its symbols, the formula, this scenario's numbers in the three modes, and "
        "what the mechanics measured. An **identity** is guaranteed by rigid-body mechanics and must hold to its "
        "tolerance (a failure makes `dynlift verify` exit 1); an **approximation** is one of the paper's "
        "simplifications, reported with its size.");
  for (const Equation& e : equations()) {
    doc.heading(3, "eq" + e.number, "Eq. (" + e.number + "): " + e.title);
    doc.formula(e.formula + "      (" + e.number + ")");
    if (!e.explanation.empty()) doc.p(e.explanation);
    if (!e.symbols.empty()) doc.list(e.symbols);
    const std::vector<std::string> steps = derivation(e.number);
    if (!steps.empty()) {
      doc.p(e.number == "9" ? "**The cam curve, written out** (Fig. 13 is drawn from exactly these):"
            : e.number == "13" ? "**Rot(φ).**"
                               : "**Derivation.**");
      for (const std::string& step : steps) doc.formula(step);
    }
    if (!e.quantities.empty()) doc.table({"quantity", "paper", "printed", "exact", "unit"}, quantityRows(st, e.quantities));
    if (e.number == "8") writePinnedOmega(doc, st);
    if (!e.checks.empty()) {
      doc.p("**Checked:** " + checkSummary(st, e.checks) + ".");
      doc.beginDetails("The verification of eq. (" + e.number + "), mode by mode");
      doc.table({"verification", "paper", "printed", "exact"}, checkRows(st, e.checks), "checks");
      doc.endDetails();
    }
  }
  int identities = 0, failed = 0;
  for (DesignMode m : kModeList) {
    const auto& r = st.run(m);
    if (!r.verification) continue;
    const IdentityTally tally = tallyIdentities(r.verification->checks);
    identities += tally.identities;
    failed += static_cast<int>(tally.failed.size());
  }
  doc.p(failed == 0 ? "**Verdict: all " + std::to_string(identities) + " identity checks hold in every feasible mode.**"
                    : "**Verdict: " + std::to_string(failed) + " of " + std::to_string(identities) +
                          " identity checks FAIL.**");
}

void writeSimplificationSection(Doc& doc, const Study& st) {
  doc.heading(2, "simplifications", "4. The paper's three simplifications and what they cost");
  doc.list({"**1. Eq. (6)** subtracts |r_{AC}| where the gap between l_{1} and l_{2} is r_{ACx}; the two agree only "
            "when AC ⟂ l_{1}.",
            "**2. The finish time t_{f}** is free in the paper, but linear momentum through the impact fixes it "
            "(t_{f}*); otherwise the impact delivers L_{B}(pre) ≠ L_{B} and the pendulum overshoots or falls short.",
            "**3. Eq. (4)** zeroes only the foot velocity along l_{1}; across l_{1} it vanishes only when the torso "
            "moves perpendicular to BA, φ* = atan2(A_{z}, A_{x}) + 90°. Otherwise the foot gets an impulse (pointing "
            "down, the floor would have to pull the foot: it hops)."});
  std::vector<std::vector<std::string>> rows;
  for (DesignMode m : kModeList) {
    const auto& r = st.run(m);
    if (!r.verification) {
      rows.push_back({toString(m), "infeasible", "", "", "", ""});
      continue;
    }
    const Verification& v = *r.verification;
    const Design& d = v.design;
    const double dL = v.pinned_impact.L_B_pre / d.L_B - 1;
    rows.push_back({toString(m), num(d.r_BF) + " vs " + num(d.r_BF_exact) + " m",
                    num(d.finish_time) + " vs " + num(d.finish_time_consistent) + " s",
                    num(100 * dL, "%+.3g") + " % (" + toString(v.pendulum.outcome) + ")",
                    num(d.lift_angle_deg) + " vs " + num(radToDeg(d.phi_star)) + " deg",
                    num(v.free_impact.v_B.norm(), "%.3g") + " m/s, " + num(v.pinned_impact.foot_impulse.norm(), "%.3g") +
                        " N s"});
  }
  doc.table({"mode", "1: |r_{BF}| vs B to l_{2}", "2: t_{f} vs t_{f}*", "2: L_{B}(pre)/L_{B} − 1 (pendulum)",
             "3: φ vs φ*", "3: foot |v_{B}|, |J_{B}|"},
            rows);
  for (DesignMode m : kModeList) {
    const auto& r = st.run(m);
    if (!r.verification) continue;
    doc.p("**Mode " + std::string(toString(m)) + ".** " + describeSimplifications(*r.verification));
  }
}

void writeExactSection(Doc& doc, const Study& st) {
  doc.heading(2, "exact", "5. The exact design");
  const auto& r = st.run(DesignMode::exact);
  if (!r.verification) {
    doc.p("The exact design is infeasible for this scenario: " + r.error);
    return;
  }
  const Verification& v = *r.verification;
  const Design& d = v.design;
  doc.p("Beyond the paper: keep D, C, |r_{D0D}| and the masses, and let the mechanics choose the rest. The lifting "
        "direction becomes φ* = atan2(A_{z}, A_{x}) + 90° = " + num(d.lift_angle_deg) +
        " deg, so the torso moves perpendicular to BA and eq. (4) holds across l_{1} too; then |r_{BF}| = |AB|, "
        "*ω_{all}(post) = L_{B}/I_{allB}, *v_{robz}(pre) = m_{all} |AB| *ω_{all} / m_{rob} from linear momentum, "
        "*ω_{rob}(pre) from (3), and t_{f} from (13): t_{f} = " + num(d.finish_time) + " s.");
  doc.formula("φ* = atan2(A_{z}, A_{x}) + 90°,   *ω_{all} = L_{B} / I_{allB},   *v_{robz} = m_{all} |r_{AB}| *ω_{all} / m_{rob},   t_{f} = |r_{D0D}| V_{c}(1/2) / (S_{c}(1/2) *v_{robz})");
  doc.p("**Derivation of φ*.**");
  for (const char* step :
       {"Step 1. The foot feels no impulse when the body point at B keeps zero velocity through a free impact: the "
        "post-impact motion is then a pure rotation about B, and every point's velocity is perpendicular to its "
        "line to B. In particular A's velocity is perpendicular to BA.",
        "Step 2. The impulse on robot and box comes from the torso moving along l_{1} (the box is at rest and the "
        "torso's motion across l_{1} is zero), so A's post-impact velocity is along l_{1}: l_{1} ⟂ BA.",
        "Step 3. BA points at atan2(A_{z}, A_{x}) from +x; turning it by a right angle towards the robot gives "
        "φ* = atan2(A_{z}, A_{x}) + 90°. Then l_{2} (through A, parallel to l_{1}) is ⟂ BA at A, so the "
        "distance from B to l_{2} is |r_{BF}| = |r_{AB}|, and eq. (8) becomes *ω_{all} = L_{B} / I_{allB}."})
    doc.formula(step);
  doc.p("**Derivation of t_{f}* (the finish time linear momentum fixes).**");
  for (const char* step :
       {"Step 1. Along l_{1} no external impulse acts on robot + box (the foot is at the CoPn): linear momentum "
        "along l_{1} is conserved, m_{rob} *v_{robz}(pre) = m_{all} *v_{allz}(post).",
        "Step 2. Eq. (4): *v_{allz} = |r_{BF}| *ω_{all}, so *v_{robz}(pre) = m_{all} |r_{BF}| *ω_{all} / m_{rob}.",
        "Step 3. Eq. (13) gives *v_{robz} from t_{f}; solving it for t_{f}: t_{f}* = |r_{D0D}| V_{c}(1/2) / "
        "(S_{c}(1/2) *v_{robz}). The paper's t_{f} is free; any other value makes the impact deliver "
        "L_{B}(pre) ≠ L_{B} (simplification 2)."})
    doc.formula(step);
  doc.p("Here t_{f}* = " + num(d.finish_time_consistent) + " s, equal to the exact design's t_{f} = " +
        num(d.finish_time) + " s; in mode paper t_{f}* = " +
        num(st.run(DesignMode::paper).verification ? st.run(DesignMode::paper).verification->design.finish_time_consistent
                                                   : std::nan("")) +
        " s against the scenario's t_{f} = " + num(st.scenario.preliminary.finish_time) + " s.");
  doc.table({"quantity", "value", "unit"},
            {{"φ*", num(d.lift_angle_deg), "deg"},
             {"t_{f}", num(d.finish_time), "s"},
             {"*v_{robz}(pre)", num(d.v_robz_pre), "m/s"},
             {"*ω_{rob}(pre)", num(d.omega_rob_pre), "rad/s"},
             {"β", num(d.beta), "rad"},
             {"foot velocity |v_{B}| (Simbody, free impact)", num(v.free_impact.v_B.norm(), "%.2e"), "m/s"},
             {"foot impulse |J_{B}| (Simbody, pinned impact)", num(v.pinned_impact.foot_impulse.norm(), "%.2e"), "N s"},
             {"L_{B}(pre) / L_{B} − 1", num(v.pinned_impact.L_B_pre / d.L_B - 1, "%.1e"), "1"},
             {"pendulum (CVODE)", toString(v.pendulum.outcome), ""}});
  doc.p("On the separatrix the side the pendulum ends on is decided by rounding; in practice the robot's legs hold "
        "the last millimetres. Values here rest on the same assumed D, I_{rob} and |r_{D0D}| as everywhere.");
}

// The one verdict (calcLiftVerdict()), in the library's words: its class, then every shortfall.
std::string verdictText(const WholeMotion& w) {
  const LiftVerdict v = calcLiftVerdict(w);
  std::string why;
  for (const std::string& r : v.reasons) why += "; " + r;
  return std::string(": verdict ") + toString(v.verdict) + (why.empty() ? std::string() : " (" + why.substr(2) + ")");
}

void writeSimulateSection(Doc& doc, const Study& st) {
  doc.heading(2, "simulate", "6. Constraints (15)–(20) and the whole lift");
  doc.p("While the box is on the floor the hand force f_{h} must not make it slip, tip or leave the floor; the foot "
        "must neither slip nor lift off. Signs: f_{h} is the hand's force on the box; f_{foot} and the impulse "
        "J_{B} of §3–§5 are the floor's on the robot, so f_{footz} > 0 in contact and a negative z is a pull the "
        "floor cannot give: a hop. τ_{h} is the hand's torque on the box and τ_{edg1}, τ_{edg2} the torques on "
        "the box about its near and far floor edges; dynlift's hand applies no torque, so **τ_{h} = 0** in (16), "
        "(17) and in every figure of the hand force (Fig. 14):");
  doc.formula("(15) |f_{hx}| < μ_{obj} (m_{obj} g − f_{hz})     (16) τ_{edg1} = τ_{h} − m_{obj} g x_{obj} + f_{hz} x_{h} − f_{hx} z_{h} < 0");
  doc.formula("(17) τ_{edg2} = τ_{h} + m_{obj} g (d_{obj} − x_{obj}) − f_{hz} (d_{obj} − x_{h}) − f_{hx} z_{h} > 0     (18) m_{obj} g − f_{hz} > 0");
  doc.formula("(19) |f_{footx}| < μ_{foot} f_{footz}     (20) f_{footz} > 0");
  doc.p("`dynlift simulate` runs the whole lift on the articulated model (inverse dynamics on Simbody, every "
        "millisecond): preliminary motion with the box on the floor (the hand force is the smallest that keeps the "
        "foot's own CoP in the foot), the plastic impact with the arms locked, the pendulum phase from CVODE, and "
        "the hold. The ZMP must stay within [S_{h}, S_{b}] while the box is on the floor and within [S_{h}, S_{t}] "
        "after it leaves.");
  std::vector<std::vector<std::string>> rows;
  for (DesignMode m : kModeList) {
    const auto& r = st.run(m);
    if (!r.motion) {
      rows.push_back({toString(m), "infeasible: " + (r.motion_error.empty() ? r.error : r.motion_error), "", "", "", "", ""});
      continue;
    }
    const WholeMotion& w = *r.motion;
    const nlohmann::json j = summarize(w);
    if (!j.contains("zmp_range_preliminary") || !j.contains("zmp_range_after")) {
      rows.push_back({toString(m), std::string(toString(w.outcome)) + verdictText(w), "", "", "", "", ""});
      continue;
    }
    std::string margins;
    for (int c = 15; c <= 20; ++c) {
      const std::string k = std::to_string(c);
      margins += "(" + k + ") " + (j["min_margins"].contains(k) ? num(j["min_margins"][k].get<double>(), "%.3g") : std::string("n/a")) + " ";
    }
    rows.push_back({toString(m),
                    std::string(toString(w.outcome)) + verdictText(w),
                    "[" + num(j["zmp_range_preliminary"][0].get<double>(), "%.3f") + ", " +
                        num(j["zmp_range_preliminary"][1].get<double>(), "%.3f") + "]",
                    "[" + num(j["zmp_range_after"][0].get<double>(), "%.3f") + ", " +
                        num(j["zmp_range_after"][1].get<double>(), "%.3f") + "]",
                    num(j["zmp_jump_at_impact"].get<double>(), "%.3g"), vec(w.impact.foot_impulse, "%.3g"), margins});
  }
  doc.table({"mode", "outcome and verdict", "ZMP before impact [m]", "ZMP after [m]", "ZMP jump [m]", "foot impulse, floor on robot [N s]",
             "smallest margins [N, N m]"},
            rows);
  const Scenario& s = st.scenario;
  doc.p("Support: S_{h} = " + num(s.robot.heel) + " m, S_{t} = " + num(s.robot.toe) + " m, S_{b} = " +
        num(s.objectFarEdgeX()) + " m. The articulated model's arms and legs carry " +
        num(s.robot.mass - s.torsoMass()) + " kg of the " + num(s.robot.mass) +
        " kg that the reduced model puts on the torso, so its impact and pendulum differ from verify's; a margin of "
        "0 means the sharing policy rides that constraint's boundary.");
  if (st.static_lift) {
    const StaticLift& sl = *st.static_lift;
    doc.p("**The static attempt** (the paper's Fig. 1(b), `dynlift simulate --static`): in the initial posture, the "
          "hand force rises from " + num(sl.start_hand_force, "%.4g") + " N to the box's weight " +
          num(s.object.mass * s.world.gravity, "%.4g") + " N. " +
          (sl.zmp_left_foot ? "The foot's CoP passes the toe at t = " + num(sl.leave_time, "%.3g") +
                                  " s (hand force " + num(sl.leave_hand_force, "%.4g") +
                                  " N): a static lift is impossible"
                            : "The foot's CoP stays in the foot: a static lift is possible here") +
          "; with the box lifted the whole-system ZMP would be at " + num(sl.zmp_final, "%.4f") + " m (toe at " +
          num(s.robot.toe) + " m).");
  }
}

void writeClaimsSection(Doc& doc, const Study& st) {
  doc.heading(2, "claims", "7. The paper's claims, tested");
  doc.p("The paper says the robot lifts the box \"without any slip, tumble and hop of the whole system\". The "
        "prescribed `simulate` of §6 cannot show a failure: it imposes the motion and fixes the ankle. Here the same "
        "lift runs in *forward dynamics* (`dynlift simulate --forward`): the foot and the box are free bodies on a "
        "floor with unilateral frictional contacts (heel, toe, both box corners), a computed-torque controller tracks "
        "the plan's joint angles without seeing any contact force, and at t_{f}/2 the arms lock. Each claim is "
        "measured on the run; FAIL means the physics says no. Every design runs with both floor models: compliant "
        "(Hunt–Crossley spheres, a stiff damped arm lock, an implicit integrator) and rigid (unilateral contacts with "
        "Coulomb friction and a projected Gauss–Seidel impulse solver, the lock one impulsive event). A rigid run whose "
        "foot leaves the floor where the stepper's controller step cannot follow it stops, and is shown as not "
        "simulated with its reason.");
  std::vector<std::string> head = {"claim"};
  std::vector<const Study::ForwardRun*> runs;
  for (ContactModel c : forwardContactModels())
    for (DesignMode m : kModeList) {
      head.push_back(std::string(toString(m)) + " (" + toString(c) + ")");
      runs.push_back(&st.forwardRun(m, c));
    }
  std::vector<std::vector<ClaimVerdict>> verdicts;
  for (const Study::ForwardRun* r : runs)
    verdicts.push_back(r->result ? calcClaimVerdicts(*r->result) : std::vector<ClaimVerdict>{});
  std::vector<ClaimVerdict> names;
  for (const auto& v : verdicts)
    if (!v.empty()) names = v;
  std::vector<std::vector<std::string>> rows;
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::vector<std::string> row = {names[k].claim};
    for (std::size_t i = 0; i < runs.size(); ++i)
      row.push_back(verdicts[i].empty() ? "not simulated (see events)"
                                        : (verdicts[i][k].holds ? "holds: " : "FAIL: ") + verdicts[i][k].measured);
    rows.push_back(row);
  }
  std::vector<std::string> verdict_row = {"verdict (the one criterion)"}, outcome = {"events (evidence)"};
  for (const Study::ForwardRun* r : runs) {
    if (!r->result) {
      verdict_row.push_back("invalid");
      outcome.push_back("no run: " + r->error);
      continue;
    }
    verdict_row.push_back(toString(r->result->verdict.verdict));
    std::string o;
    for (const std::string& c : r->result->outcomes) o += (o.empty() ? "" : ", ") + c;
    outcome.push_back(o.empty() ? "none" : o);
  }
  rows.push_back(verdict_row);
  rows.push_back(outcome);
  doc.table(head, rows, "checks");
  std::string plan_jumps;
  for (DesignMode m : kModeList) {
    const auto& r = st.run(m);
    if (!r.motion) continue;
    const nlohmann::json j = summarize(*r.motion);
    if (j.contains("zmp_jump_at_impact"))
      plan_jumps += std::string(plan_jumps.empty() ? "" : ", ") + toString(m) + " " +
                    num(1e3 * std::abs(j["zmp_jump_at_impact"].get<double>()), "%.3g") + " mm";
  }
  if (!plan_jumps.empty())
    doc.p("For comparison, the prescribed plan's own ZMP jump at the impact (§6, the box's support vanishing at once): " +
          plan_jumps + ".");
  doc.p("Thresholds: slip and hop 1 mm, box slide and corner "
        "lift 1 mm before the impact, tumble 5° of foot pitch or the CoM off the foot at the end; the ZMP is \"in the "
        "support\" when the foot's centre of pressure keeps 1 mm from heel and toe and no box corner carries load "
        "after the lock (a ZMP measured from contact forces is inside their hull by construction, so it fails where "
        "the foot would start to turn); it \"changes little\" when it moves less than a tenth of the foot within 50 "
        "ms of the lock. Contact (Hunt–Crossley, modulus " + num(st.scenario.contact.stiffness, "%.3g") +
        " Pa) and control gains are *assumed* (the paper gives none). The two contact models are not tuned to "
        "agree: where a verdict differs between them, the measured value sits near its limit (the foot's slip in "
        "mode paper) or the models differ in kind (a rigid contact does not deflect; the compliant sole rocks on its "
        "0.35 mm penetration).");
}

// The command-line arguments that select the report's scenario (every exercise command starts
// with them).
std::string scenarioArgs(const RunDescription& run) {
  std::string a;
  if (run.scenario_origin.rfind("built-in", 0) != 0) a += "--scenario " + run.scenario_origin;
  for (const std::string& o : run.overrides) a += (a.empty() ? "" : " ") + std::string("--set ") + o;
  return a;
}

void writeExercisesSection(Doc& doc, const Study& st, const RunDescription& run) {
  doc.heading(2, "exercises", "10. Exercises");
  doc.p("Each exercise is worked on this report's scenario; every number of a solution is computed by dynlift "
        "when the report is written. The command after each solution runs the same case on dynlift itself.");
  std::vector<Exercise> exercises;
  try {
    exercises = calcExercises(st.scenario, scenarioArgs(run));
  } catch (const std::exception& e) {
    doc.p(std::string("No exercises for this scenario: ") + e.what());
    return;
  }
  int k = 0;
  for (const Exercise& x : exercises) {
    ++k;
    doc.heading(3, "exercise" + std::to_string(k), "Exercise " + std::to_string(k) + ": " + x.title);
    doc.p(x.question);
    doc.beginDetails("Solution");
    for (const std::string& step : x.steps) doc.formula(step);
    doc.p("**Answer: " + x.answer_text + " " + x.unit + ".** Try it: `" + x.command + "` (" + x.comment + ").");
    doc.endDetails();
  }
}

void writeGlossarySection(Doc& doc) {
  doc.heading(2, "glossary", "11. Glossary");
  doc.p("Every symbol of this report, in its notation and the paper's. A star * marks a quantity in Σ*, the frame "
        "along and across the lifting line; \"pre\" and \"post\" mark values just before and after the impact, "
        "marks the printed paper lost in eqs. (2) and (3). The paper calls the toe S_{f}, S_{t} and S_{i} in three "
        "places and the hand's start C_{e}; this report writes S_{t} and C throughout. Keys are scenario keys "
        "(`--set KEY=VALUE`) or the JSON keys of `dynlift design --json` and `dynlift verify --json`.");
  std::vector<std::vector<std::string>> rows;
  for (const GlossaryEntry& g : glossary()) {
    std::string sym = g.symbol;
    for (const std::string& a : g.aliases) sym += ", " + a;
    rows.push_back({sym, g.paper, g.meaning, g.unit, g.key.empty() ? "–" : "`" + g.key + "`"});
  }
  doc.table({"symbol", "paper", "meaning", "unit", "key"}, rows, "glossary");
}

const char* kCss = R"css(
body{font-family:"DejaVu Sans",Helvetica,Arial,sans-serif;max-width:1100px;margin:2em auto;padding:0 1em;color:#222;line-height:1.45}
h1{font-size:1.7em;border-bottom:2px solid #1f77b4;padding-bottom:.2em}
h2{margin-top:2em;border-bottom:1px solid #ccc;padding-bottom:.15em}
h3{margin-top:1.5em;color:#1f3b73}
table{border-collapse:collapse;margin:.6em 0 1em;font-size:.9em}
th,td{border:1px solid #ccc;padding:.25em .55em;vertical-align:top;text-align:left}
th{background:#f0f4f8}
td.bad{background:#fdd;font-weight:bold}
table.checks td{font-size:.92em}
.formula{white-space:pre-wrap;font-family:"DejaVu Serif",Georgia,serif;font-size:1.08em;background:#f7f7f2;border-left:3px solid #1f77b4;padding:.45em .9em;margin:.6em 0;overflow-x:auto}
figure{margin:1.5em 0;padding:.6em;border:1px solid #ddd;background:#fff}
figure img{max-width:100%;height:auto;display:block;margin:0 auto}
figcaption{font-size:.9em;margin-top:.5em}
.files{color:#666;font-family:"DejaVu Sans Mono",monospace;font-size:.85em}
.lead{font-size:1.05em;background:#eef5fb;padding:.7em 1em;border-radius:4px}
code{font-family:"DejaVu Sans Mono",monospace;font-size:.92em}
nav ol{columns:2}
aside.keyideas{background:#f4f8ee;border:1px solid #b9d39a;border-radius:4px;padding:.4em 1.1em;margin:1em 0}
aside.keyideas h2{margin-top:.3em;border:none}
details{margin:.4em 0 1em}
details>summary{cursor:pointer;color:#1f3b73}
table.glossary td:first-child{white-space:nowrap}
.lift-animation{margin:1em 0;padding:.6em;border:1px solid #ddd;background:#fff}
.lift-canvas{width:100%;height:auto;display:block}
.lift-controls{display:flex;gap:.5em;align-items:center;margin-top:.3em}
.lift-scrubber{flex:1}
.lift-time{font-family:"DejaVu Sans Mono",monospace;min-width:7em}
@page{margin:18mm 16mm}
@media print{
  body{max-width:100%;margin:0;padding:0;font-size:10pt}
  nav,.lift-controls{display:none}
  figure,table,.formula,aside{break-inside:avoid;page-break-inside:avoid}
  figure img{max-width:100%;max-height:230mm}
  h2,h3{break-after:avoid;page-break-after:avoid}
  details>summary{list-style:none}
  .formula{white-space:pre-wrap;overflow:visible}
}
)css";

std::string filesOf(const std::string& name) {
  return "figures/" + name + ".csv, .gp, .svg, .png";
}

}  // namespace

// The design's verdict of one mode from the study's runs: forward dynamics judges (design_judge.h).
DesignVerdict studyVerdict(const Study& st, DesignMode m) {
  const Study::ModeRun& r = st.run(m);
  const ForwardResult* runs[2] = {nullptr, nullptr};
  std::string errors[2] = {"not run", "not run"};
  for (ContactModel c : st.forward.empty() ? std::vector<ContactModel>{} : forwardContactModels()) {
    const Study::ForwardRun& f = st.forwardRun(m, c);
    const int i = c == ContactModel::rigid ? 1 : 0;
    runs[i] = f.result ? &*f.result : nullptr;
    errors[i] = f.error.empty() ? "not run" : f.error;
  }
  return calcDesignVerdict(designLabel(m, st.scenario_name), r.reduced ? &*r.reduced : nullptr,
                           r.motion ? &*r.motion : nullptr, runs[0], errors[0], runs[1], errors[1]);
}

// The "Does it lift?" box: per mode the design's sentence, then every model's class.
std::vector<std::string> verdictBox(const Study& st) {
  std::string names;
  for (LiftVerdictClass c : allLiftVerdictClasses()) names += (names.empty() ? "" : ", ") + std::string(toString(c));
  std::vector<std::string> items;
  for (DesignMode m : kModeList) items.push_back(studyVerdict(st, m).sentence);
  items.push_back(
      "**How it is judged.** Forward dynamics, where nothing is prescribed, is the judge, with both contact models "
      "(compliant and rigid); the closed form and the articulated inverse dynamics explain why. A lift succeeds when "
      "the upper body ends upright (within 2 % of φ_{A} of the vertical through B), the box rises to its designed "
      "height z_{lift}, the foot neither hops (1 mm) nor slips (1 mm) nor tips (5°), the box neither slides "
      "nor tips before the impact, the ZMP stays in the support, and, in the prescribed models, (15)–(20) hold "
      "throughout. A quantity within 5 % of its limit, or a check that the two contact models decide differently, "
      "is borderline: a threshold never decides alone. The classes, worst first: " + names + ".");
  for (DesignMode m : kModeList) {
    const Study::ModeRun& r = st.run(m);
    std::string line = std::string("**") + toString(m) + "**: reduced model ";
    line += r.reduced ? toString(r.reduced->verdict) : "not run";
    line += " · articulated model ";
    line += r.motion ? toString(calcLiftVerdict(*r.motion).verdict) : "not run";
    for (ContactModel c : st.forward.empty() ? std::vector<ContactModel>{} : forwardContactModels()) {
      const Study::ForwardRun& f = st.forwardRun(m, c);
      line += std::string(" · forward (") + toString(c) + ") " + (f.result ? toString(f.result->verdict.verdict) : "invalid");
    }
    items.push_back(line + ".");
  }
  return items;
}

ReportDocuments formatReport(const Study& st, const std::vector<FigureData>& figures,
                             const std::vector<std::string>& svgs, const RunDescription& run) {
  Doc doc;
  const std::string title = "dynlift report: Dynamic Lifting Motion of Humanoid Robots, worked example";
  doc.rawHtml("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>" + htmlEscape(title) +
              "</title>\n<style>" + kCss + "</style></head><body>\n");
  doc.heading(1, "top", title);
  const Verification& v = st.verification();
  const Design& d = v.design;
  const WholeMotion& w = st.motion();
  const auto& ex = st.run(DesignMode::exact);
  doc.p("H. Arisumi, J.-R. Chardonnet, A. Kheddar, K. Yokoi, \"Dynamic Lifting Motion of Humanoid Robots\", ICRA "
        "2007, pp. 2661–2667: every equation re-derived for one scenario, measured with rigid-body mechanics "
        "(Simbody) and the post-impact pendulum (SUNDIALS CVODE), and every reproducible figure redrawn from "
        "dynlift's own numbers.", "lead");
  std::vector<std::string> glance;
  if (st.static_lift)
    glance.push_back(st.static_lift->zmp_left_foot
                         ? "**The box cannot be lifted statically**: the foot's CoP passes the toe before the hand "
                           "carries the box's weight (Fig. 1(b) premise)."
                         : "This scenario's box could be lifted statically (the paper's premise does not hold).");
  glance.push_back("**Mode " + std::string(toString(st.mode)) + "** (φ = " + num(d.lift_angle_deg) + " deg, t_{f} = " +
                   num(d.finish_time) + " s): the impact delivers L_{B}(pre) = " + num(v.pinned_impact.L_B_pre) +
                   " against L_{B} = " + num(d.L_B) + " kg m^{2}/s; the pendulum " + toString(v.pendulum.outcome) +
                   "; the foot takes an impulse of " + num(v.pinned_impact.foot_impulse.norm(), "%.3g") +
                   " N s. The articulated lift: " + toString(calcLiftVerdict(w).verdict) + ".");
  if (ex.verification)
    glance.push_back("**The exact design** (φ* = " + num(ex.verification->design.lift_angle_deg) + " deg, t_{f} = " +
                     num(ex.verification->design.finish_time) + " s) puts the CoPn at B: foot impulse " +
                     num(ex.verification->pinned_impact.foot_impulse.norm(), "%.1e") + " N s.");
  for (DesignMode m : kModeList) glance.push_back(std::string("mode ") + toString(m) + ": " + modeSummary(st.run(m)));
  doc.box("verdict", "Does it lift? The verdict of each design", verdictBox(st));
  doc.box("keyideas", "Key ideas",
          {"**Support and ZMP.** The zero-moment point (ZMP) is the point on the floor about which gravity and "
           "inertia of the whole system have no horizontal moment: where the floor's resultant force acts. A robot "
           "stands only while the ZMP is inside its support: the foot [S_{h}, S_{t}] (heel to toe), or, while "
           "the hand still rests on the box on the floor, the foot and the box together [S_{h}, S_{b}]. The centre "
           "of pressure (CoP) of one contact is the same point for that contact alone.",
           "**Momentum transfer.** The box's CoM is ahead of the toes, so a steady pull would move the ZMP past "
           "the toe. Instead the torso builds momentum while the box still gives support, grasps the box "
           "impulsively (a plastic impact), and robot and box then turn together about the foot centre B.",
           "**The CoPn.** The centre of percussion (CoPn) is the body point whose velocity the impact does not "
           "change: the impulse's translation and rotation cancel there. The paper puts it at B so that the foot "
           "feels no impulse: no slip, no hop.",
           "**The energy threshold, eq. (1).** After the impact the body is an inverted pendulum about B. It "
           "reaches upright only if its kinetic energy L_{B}^{2}/(2 I_{allB}) pays for raising the CoM A by "
           "|r_{AB}|(1 − cos φ_{A}). Exactly that much is the **separatrix**: the one motion that creeps to upright "
           "and stops there; more crosses upright, less falls back."});
  doc.p("Read before the summary: L_{B} is the angular momentum about B that eq. (1) asks for; L_{B}(pre) is "
        "what the torso's pre-impact motion actually carries about B (measured on Simbody), so the pendulum reaches "
        "upright when L_{B}(pre) ≥ L_{B}. |v_{B}| is the speed of the body point at B just after a free impact "
        "(nothing holds the foot) and |J_{B}| the impulse the floor must give the robot at B when the foot is held "
        "(a pinned impact); both vanish when the CoPn is at B. A foot impulse whose vertical part J_{Bz} is "
        "negative means the floor would have to pull the foot down: the foot hops. Every symbol is in the "
        "glossary (§11).");
  doc.heading(2, "glance", "At a glance");
  doc.list(glance);
  for (std::size_t i = 0; i < figures.size(); ++i)
    if (figures[i].name == "fig16_snapshots")
      doc.figure("glance-fig16", figures[i].title, "The lift of mode " + std::string(toString(st.mode)) +
                                                       " on the articulated model (details in §8).",
                 svgs[i], "figures/" + figures[i].name + ".svg", filesOf(figures[i].name));
  doc.p("**The lift, animated** (mode " + std::string(toString(st.mode)) + ", the samples of `dynlift simulate`): the "
        "robot and the box, the ZMP (red) and the foot's CoP (green) on the floor, the floor's force on the foot "
        "and the hand's force on the box as arrows. Play, pause, drag the time or change the speed; `dynlift serve` "
        "shows the same animation for any scenario.");
  doc.rawHtml(formatLiftAnimationHtml(st.scenario, w));
  doc.rawHtml("<nav><ol><li><a href=\"#model\">The model and its conventions</a></li><li><a href=\"#scenario\">The "
              "scenario</a></li><li><a href=\"#equations\">The design, equation by equation</a></li><li><a "
              "href=\"#simplifications\">The three simplifications</a></li><li><a href=\"#exact\">The exact "
              "design</a></li><li><a href=\"#simulate\">Constraints and the whole lift</a></li><li><a "
              "href=\"#claims\">The paper's claims, tested</a></li><li><a "
              "href=\"#figures\">Figures</a></li><li><a href=\"#files\">Files</a></li><li><a "
              "href=\"#exercises\">Exercises</a></li><li><a href=\"#glossary\">Glossary</a></li></ol></nav>\n");

  writeModelSection(doc);
  writeScenarioSection(doc, st, run);
  writeEquationSection(doc, st);
  writeSimplificationSection(doc, st);
  writeExactSection(doc, st);
  writeSimulateSection(doc, st);
  writeClaimsSection(doc, st);

  doc.heading(2, "figures", "8. Figures");
  doc.p("Each figure is drawn by gnuplot from the CSV beside it (folder figures/), with the script that drew it: "
        "`gnuplot NAME.gp` in that folder redraws it. Captions say what is exact and what rests on the values the "
        "paper does not give (I_{rob}, D, φ, |r_{D0D}|, t_{f}, μ_{foot}, the torso pitch and all limb masses). The "
        "paper's Figs. 1–3, 6–9 are sketches and Figs. 17–18 are of the experiment: they have nothing to reproduce.");
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const FigureData& f = figures[i];
    doc.figure("fig-" + f.name, f.title, f.caption, svgs[i], "figures/" + f.name + ".svg", filesOf(f.name));
  }

  doc.heading(2, "files", "9. Files of this report");
  doc.list({"report.html (this page, self-contained) and report.md",
            "design/{paper,printed,exact}.json: `dynlift design --json --mode M`",
            "verify/{paper,printed,exact}.json: `dynlift verify --json --mode M`",
            "simulate/{paper,printed,exact}/motion.csv and summary.json: `dynlift simulate --mode M`",
            "simulate/static/static_lift.csv and static_summary.json: `dynlift simulate --static`",
            "simulate/forward/CONTACT/{paper,printed,exact}/forward.csv and forward_summary.json: `dynlift simulate "
            "--forward --contact CONTACT --mode M`",
            "figures/NAME.{csv,gp,svg,png}: `dynlift figures`"});
  writeExercisesSection(doc, st, run);
  writeGlossarySection(doc);
  doc.rawHtml("</body></html>\n");
  const std::set<std::string>& symbols = doc.symbols();
  return {doc.html(), "<!-- Generated by dynlift report. -->\n" + doc.md(),
          std::vector<std::string>(symbols.begin(), symbols.end())};
}

std::string formatMarkupHtml(const std::string& markup) { return inlineHtml(markup); }

ReportSections formatReportSections(const Study& st) {
  ReportSections out;
  Doc walkthrough;
  writeEquationSection(walkthrough, st);
  out.walkthrough = walkthrough.html();
  Doc checks;
  std::vector<std::string> ids;
  for (DesignMode m : kModeList)
    if (st.run(m).verification && ids.empty())
      for (const Check& c : st.run(m).verification->checks) ids.push_back(c.id);
  checks.table({"verification", "paper", "printed", "exact"}, checkRows(st, ids), "checks");
  out.checks = checks.html();
  Doc verdict;
  verdict.box("verdict", "Does it lift? The verdict of each design", verdictBox(st));
  out.verdict = verdict.html();
  Doc glossary;
  writeGlossarySection(glossary);
  out.glossary = glossary.html();
  return out;
}

// ---------------------------------------------------------------------------------------------

int defaultJobs() {
  const unsigned n = std::thread::hardware_concurrency();
  return static_cast<int>(std::max(2u, n));
}

namespace {

class Progress {
 public:
  Progress(std::ostream& out, const char* command) : out_(out), command_(command), t0_(Clock::now()) {}
  void operator()(const std::string& stage) {
    const double s = std::chrono::duration<double>(Clock::now() - t0_).count();
    char b[32];
    std::snprintf(b, sizeof b, "[%6.2f s] ", s);
    out_ << "dynlift " << command_ << ": " << b << stage << std::endl;  // flushed: one line per stage, live
  }

 private:
  using Clock = std::chrono::steady_clock;
  std::ostream& out_;
  const char* command_;
  Clock::time_point t0_;
};

std::vector<std::string> readSvgs(const std::vector<FigureData>& figures, const std::string& dir) {
  std::vector<std::string> out;
  for (const FigureData& f : figures) {
    std::ifstream in(dir + "/" + f.name + ".svg", std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    out.push_back(s.str());
  }
  return out;
}

void reportWarnings(const std::vector<std::string>& warnings, std::ostream& out) {
  for (const std::string& w : warnings) out << "dynlift: gnuplot warning: " << w << std::endl;
}

}  // namespace

void writeReport(const Scenario& scenario, DesignMode mode, const RunDescription& run, const std::string& out_dir,
                 int jobs, std::ostream& progress) {
  StagingFolder::checkTarget(out_dir, StagingFolder::Commit::replace, kReportMarker);
  Progress say(progress, "report");
  StagingFolder stage(out_dir, StagingFolder::Commit::replace, kReportMarker);
  Study st = runStudy(scenario, mode, [&](const std::string& s) { say(s); });
  st.scenario_name = scenarioName(run.scenario_origin);
  for (DesignMode m : kModeList) {
    const auto& r = st.run(m);
    if (!r.verification) continue;
    const std::string name = std::string(toString(m)) + ".json";
    stage.writeFile("design/" + name, checkedJson(toJson(r.verification->design), "design/" + name));
    stage.writeFile("verify/" + name, checkedJson(toJson(*r.verification), "verify/" + name));
    if (!r.motion) continue;
    const std::string dir = std::string("simulate/") + toString(m) + "/";
    stage.writeFile(dir + "motion.csv", formatMotionCsv(r.motion->samples));
    nlohmann::json summary = summarize(*r.motion);
    addDesignVerdict(summary, studyVerdict(st, m));
    stage.writeFile(dir + "summary.json", checkedJson(summary, dir + "summary.json"));
  }
  for (const Study::ForwardRun& f : st.forward) {
    if (!f.result) continue;
    const std::string dir = std::string("simulate/forward/") + toString(f.contact) + "/" + toString(f.mode) + "/";
    stage.writeFile(dir + "forward.csv", formatForwardCsv(*f.result));
    const DesignVerdict design = studyVerdict(st, f.mode);
    stage.writeFile(dir + "forward_summary.json", checkedJson(summarize(*f.result, &design), dir + "forward_summary.json"));
  }
  stage.writeFile("simulate/static/static_lift.csv", formatMotionCsv(st.static_lift->samples));
  stage.writeFile("simulate/static/static_summary.json",
                  checkedJson(summarize(*st.static_lift, scenario), "simulate/static/static_summary.json"));
  say("JSON and CSV outputs written");
  const SweepResult feasibility_map = runFeasibilityMap(scenario);
  std::vector<FigureData> figs = calcFigures(FigureSource::study, {&st, &feasibility_map});
  say("figure data (" + std::to_string(figs.size()) + " figures, the feasibility map's sweep included)");
  if (run.robustness_samples > 0) {
    RobustnessSpec spec;
    spec.samples = run.robustness_samples;
    spec.seed = 1;
    spec.boundary_steps = 0;
    spec.measure_names = forwardMeasureNames();
    const RobustnessStudy rs = runRobustness(scenario, spec, forwardOutcome(scenario, mode, ForwardOptions{}), threadRunner(0));
    stage.writeFile("robustness/robustness.csv", formatRobustnessCsv(rs));
    stage.writeFile("robustness/robustness_summary.json",
                    checkedJson(robustnessSummary(rs), "robustness/robustness_summary.json"));
    for (FigureData& f : calcFigures(FigureSource::robustness, {nullptr, nullptr, &rs})) figs.push_back(std::move(f));
    say("robustness study (" + std::to_string(rs.samples.size()) + " samples)");
  }
  const auto warnings = drawFigures(figs, stage, "figures", jobs);
  reportWarnings(warnings, progress);
  say("gnuplot: SVG and PNG of every figure");
  const ReportDocuments docs = formatReport(st, figs, readSvgs(figs, stage.path() + "/figures"), run);
  stage.writeFile("report.html", docs.html);
  stage.writeFile("report.md", docs.md);
  stage.writeFile(kReportMarker, "This folder was written by `dynlift report`, which may replace it.\n");
  say("report.html and report.md written");
  stage.commit();
  say("done: the report is " + (fs::path(stage.target()) / "report.html").string());
}

std::vector<std::string> writeFigures(const Scenario& scenario, DesignMode mode, const std::string& out_dir, int jobs,
                                      std::ostream& progress) {
  StagingFolder::checkTarget(out_dir, StagingFolder::Commit::merge);
  Progress say(progress, "figures");
  StagingFolder stage(out_dir, StagingFolder::Commit::merge);
  Study st = runStudy(scenario, mode, [&](const std::string& s) { say(s); });
  const SweepResult feasibility_map = runFeasibilityMap(scenario);
  std::vector<FigureData> figs = calcFigures(FigureSource::study, {&st, &feasibility_map});
  say("figure data (" + std::to_string(figs.size()) + " figures, the feasibility map's sweep included)");
  const auto warnings = drawFigures(figs, stage, "", jobs);
  reportWarnings(warnings, progress);
  say("gnuplot: SVG and PNG of every figure");
  stage.commit();
  say("done: " + stage.target());
  std::vector<std::string> names;
  for (const FigureData& f : figs) names.push_back(f.name);
  return names;
}

}  // namespace dynlift
