#pragma once
/// @file
/// The whole lift as an animation inside report.html: the same script as `dynlift serve`'s
/// page (verify/serve/assets/lift_animation.js, compiled in), with the motion samples inline
/// as JSON, so the report stays one self-contained file and the two animations cannot differ.

#include <string>
#include <string_view>
#include <vector>

#include "model/scenario.h"
#include "solver/motion/whole_motion.h"

namespace dynlift {

/// @return the animation's script, verify/serve/assets/lift_animation.js as it was built.
std::string_view liftAnimationScript();

/// The columns of the simulate samples the animation reads (a subset of motion.csv's).
/// @return their names, in the order of liftAnimationData()'s rows.
const std::vector<std::string>& liftAnimationColumns();

/// The animation's data: `{"values": {KEY: value, ...}, "samples": {"columns", "rows"}}`, the
/// scenario's values (link lengths, foot, box) and at most `max_rows` samples, evenly thinned,
/// the first and the last kept; numbers to 6 significant digits, a non-finite one as null.
/// @param scenario the scenario the motion was simulated for.
/// @param motion the whole lift (`dynlift simulate`).
/// @param max_rows the most samples to keep (at least 2).
/// @return the JSON text, with no "</" in it (it goes inside a script element).
std::string liftAnimationData(const Scenario& scenario, const WholeMotion& motion, std::size_t max_rows);

/// @param scenario the scenario the motion was simulated for.
/// @param motion the whole lift.
/// @return the HTML of the animation: a container, its data as a JSON script element, and the
///         script, which finds the container by its data-lift-animation attribute.
std::string formatLiftAnimationHtml(const Scenario& scenario, const WholeMotion& motion);

}  // namespace dynlift
