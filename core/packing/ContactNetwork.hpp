#pragma once
// The contact network of a packing: its contacts, the rattlers, and the counts of the paper's
// isostaticity argument (Sec. I): N_c contacts between the N' non-rattlers, N_c^iso = 2N' - 1 in
// two dimensions with periodic boundaries, z = 2 N_c / N'.
//
// Rattler rule (DESIGN.md section 1): disks with fewer than d + 1 = 3 contacts are removed, and
// their contacts with them, repeatedly until none is left. A pair touching through two images
// counts as two contacts.
#include "packing/Contact.hpp"
#include <string>
#include <vector>

namespace jamscope {

enum class Jamming { Unjammed, Isostatic, Hyperstatic };
std::string toString(Jamming j);

template <class Real>
class ContactNetwork {
public:
    ContactNetwork(int n, std::vector<Contact<Real>> contacts);

    int size() const { return static_cast<int>(rattler_.size()); }
    /// Every contact, rattlers' included.
    const std::vector<Contact<Real>>& contacts() const { return contacts_; }
    /// Contacts between non-rattlers: the network that carries the load.
    const std::vector<Contact<Real>>& backbone() const { return backbone_; }
    bool isRattler(int i) const { return rattler_[i] != 0; }
    int rattlerCount() const { return size() - nonRattlers_; }
    int nonRattlerCount() const { return nonRattlers_; }
    /// N_c: contacts between non-rattlers.
    int contactCount() const { return static_cast<int>(backbone_.size()); }
    /// N_c^iso = 2 N' - 1, or 0 when every disk is a rattler.
    int isostaticContactCount() const { return nonRattlers_ > 0 ? 2 * nonRattlers_ - 1 : 0; }
    /// z = 2 N_c / N' (0 when every disk is a rattler).
    double coordination() const;
    Jamming jamming() const;

    /// The backbone contacts as sorted pair images: two states with equal lists are in the same
    /// geometric family.
    std::vector<PairImage> pairs() const;
    /// A stable 64-bit hash (FNV-1a) of pairs(), as 16 hexadecimal digits.
    std::string identity() const;

private:
    std::vector<Contact<Real>> contacts_;
    std::vector<Contact<Real>> backbone_;
    std::vector<char> rattler_;
    int nonRattlers_ = 0;
};

std::string networkIdentity(const std::vector<PairImage>& pairs);

} // namespace jamscope
