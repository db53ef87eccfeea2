// Which contacts carry no tangential force of their own: those held by a softening bond whose
// type has contact_shear = "off" (bond_type[].contact_shear; docs/model-reference.md).  Then
// the bond's shear spring alone carries the pair's shear until the bond breaks, as in a
// contact-bond model, instead of acting beside the contact's spring and friction.
//
// The mask is per pair of the neighbour list, rebuilt with the list (a rebuild reorders the
// pairs) and cleared pair by pair as bonds break; the force loop reads one byte per contact.
#include <algorithm>

#include "fragdem/engine/engine.hpp"

namespace fragdem::engine {

namespace {
// The index of the pair (lo, hi) in the half list, or -1 when the two are not listed
// (surfaces farther apart than the skin: no contact to switch off).
long long pair_index(const neighbor::PairList& pl, std::uint32_t lo, std::uint32_t hi) {
  if (lo >= pl.offset.size() - 1) return -1;
  const auto* first = pl.partner.data() + pl.offset[lo];
  const auto* last = pl.partner.data() + pl.offset[lo + 1];
  const auto* it = std::find(first, last, hi);
  return it == last ? -1 : it - pl.partner.data();
}
// The list index of the pair that bond k holds, or -1.
long long pair_of_bond(const neighbor::PairList& pl, const world::BondStore& b, std::size_t k) {
  return pair_index(pl, std::min(b.slot_a[k], b.slot_b[k]), std::max(b.slot_a[k], b.slot_b[k]));
}
}  // namespace

void Engine::refresh_bond_shear_mask() {
  const auto& b = world_.bonds;
  bond_shear_mask_.clear();
  bond_shear_mask_revision_ = b.revision();
  if (b.model != world::BondModel::kSoftening ||
      std::all_of(b.contact_shear.begin(), b.contact_shear.end(),
                  [](std::uint8_t on) { return on != 0; }))
    return;
  const auto& pl = list_.pairs;
  if (pl.offset.empty()) return;
  bond_shear_mask_.assign(pl.size(), 0);
  for (std::size_t k = 0; k < b.size(); ++k) {
    if (b.contact_shear[k]) continue;
    const long long at = pair_of_bond(pl, b, k);
    if (at >= 0) bond_shear_mask_[static_cast<std::size_t>(at)] = 1;
  }
}

void Engine::clear_bond_shear_mask(std::size_t bond) {
  if (bond_shear_mask_.empty()) return;
  const long long at = pair_of_bond(list_.pairs, world_.bonds, bond);
  if (at >= 0) bond_shear_mask_[static_cast<std::size_t>(at)] = 0;
}

}  // namespace fragdem::engine
