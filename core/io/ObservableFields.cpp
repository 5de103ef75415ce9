#include "io/ObservableFields.hpp"
#include "io/TextFile.hpp"

namespace jamscope {

std::string measureName(Protocol p) {
    switch (p) {
    case Protocol::Shear:
        return "shear";
    case Protocol::Polydispersity:
        return "poly";
    case Protocol::Compression:
        return "bulk";
    }
    return "";
}

template <class Real>
std::vector<std::pair<std::string, std::string>>
observableFields(Protocol protocol, Ensemble ensemble, const StateRecord<Real>& r) {
    using text::number;
    std::vector<std::pair<std::string, std::string>> f;
    f.emplace_back(strainName(protocol), number(r.strain));
    f.emplace_back("potential_energy_U", number(r.potentialEnergy));
    if (ensemble == Ensemble::FixedPressure)
        f.emplace_back("enthalpy_H", number(r.energy));
    f.emplace_back("pressure", number(r.pressure));
    if (protocol != Protocol::Compression)
        f.emplace_back("phi", number(r.phi));
    f.emplace_back("area", number(r.area));
    const std::string prefix = measureName(protocol);
    if (protocol != Protocol::Compression)
        f.emplace_back(prefix + "_stress", number(r.stress));
    f.emplace_back(prefix + "_modulus", number(r.modulus));
    f.emplace_back(prefix + "_modulus_affine", number(r.modulusAffine));
    f.emplace_back("contacts", std::to_string(r.contacts));
    f.emplace_back("contacts_iso", std::to_string(r.contactsIso));
    f.emplace_back("rattlers", std::to_string(r.rattlers));
    f.emplace_back("z", number(r.z));
    f.emplace_back("force_balance", number(r.gradient));
    f.emplace_back("network", r.network);
    return f;
}

template std::vector<std::pair<std::string, std::string>>
observableFields(Protocol, Ensemble, const StateRecord<double>&);
template std::vector<std::pair<std::string, std::string>>
observableFields(Protocol, Ensemble, const StateRecord<long double>&);

} // namespace jamscope
