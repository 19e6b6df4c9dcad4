#pragma once
/// \file
/// \brief The collision part of a MoveIt SRDF: which link pairs are never checked.
///
/// Read: `<disable_collisions link1= link2= reason=/>` pairs, MoveIt 2's
/// `<disable_default_collisions link=/>` (every pair with that link) and
/// `<enable_collisions link1= link2=/>` (checked again despite the two before). Every other
/// element (groups, end effectors, virtual joints) is a MoveIt matter and ignored.
/// Written: the pairs `m3plan check-robot` finds, in the form MoveIt's setup assistant writes.

#include <string>
#include <utility>
#include <vector>

namespace m3plan::model {

/// \brief A link pair and why it is not checked (SRDF `reason`: Adjacent, Never, Default, ...).
struct DisabledCollision {
  std::string link1;
  std::string link2;
  std::string reason;
};

/// \brief What an SRDF says about collision checking.
struct SrdfCollisionRules {
  std::string robotName;
  std::vector<DisabledCollision> disabled;
  std::vector<std::string> disabledDefaultLinks;
  std::vector<std::pair<std::string, std::string>> enabled;
};

/// \brief Parses SRDF text (tinyxml2). Throws ModelError naming `source` and the line at fault
/// for malformed XML, a root that is not `<robot>`, or an element without its link attributes.
SrdfCollisionRules parseSrdf(const std::string& text, const std::string& source);

/// \brief SRDF text holding `rules` (robot name and disabled pairs only).
std::string writeSrdf(const SrdfCollisionRules& rules);

}  // namespace m3plan::model
