#include "io/CsvFile.hpp"
#include "io/AtomicFile.hpp"
#include "io/ObservableFields.hpp"
#include "io/TextFile.hpp"

namespace jamscope {

namespace {

void appendRow(std::string& out, const std::vector<std::string>& cells) {
    for (std::size_t k = 0; k < cells.size(); ++k)
        out += (k ? "," : "") + cells[k];
    out += '\n';
}

std::string pairsText(const std::vector<PairImage>& pairs) {
    std::string out;
    for (const PairImage& q : pairs)
        out += (out.empty() ? "" : " ") + std::to_string(q.i) + ":" + std::to_string(q.j) + ":" +
               std::to_string(q.n1) + ":" + std::to_string(q.n2);
    return out;
}

} // namespace

template <class Real>
std::string observablesCsv(const Trajectory<Real>& t) {
    std::string out;
    for (std::size_t k = 0; k < t.observables.size(); ++k) {
        const auto fields = observableFields(t.protocol, t.ensemble, t.observables[k]);
        if (k == 0) {
            std::vector<std::string> header{"step"};
            for (const auto& f : fields)
                header.push_back(f.first);
            appendRow(out, header);
        }
        std::vector<std::string> row{std::to_string(k)};
        for (const auto& f : fields)
            row.push_back(f.second);
        appendRow(out, row);
    }
    return out;
}

std::string eventsCsv(Protocol protocol, Ensemble ensemble,
                      const std::vector<ContactChange>& events) {
    std::string out;
    appendRow(
        out, {"step", "strain", "bracket_low", "bracket_high", "type",
              ensemble == Ensemble::FixedPressure ? "delta_enthalpy_H" : "delta_potential_energy_U",
              "delta_" + measureName(protocol) + "_modulus", "displacement_excess", "added",
              "removed", "added_pairs", "removed_pairs", "jamming"});
    using text::number;
    for (const ContactChange& e : events)
        appendRow(out, {std::to_string(e.stepIndex), number(e.strain), number(e.bracketLow),
                        number(e.bracketHigh), toString(e.type), number(e.dEnergy),
                        number(e.dModulus), number(e.displacementExcess),
                        std::to_string(e.added.size()), std::to_string(e.removed.size()),
                        pairsText(e.added), pairsText(e.removed), toString(e.jamming)});
    return out;
}

template <class Real>
void writeObservablesCsv(const std::string& path, const Trajectory<Real>& t) {
    writeFileAtomically(path, observablesCsv(t));
}

void writeEventsCsv(const std::string& path, Protocol protocol, Ensemble ensemble,
                    const std::vector<ContactChange>& events) {
    writeFileAtomically(path, eventsCsv(protocol, ensemble, events));
}

template std::string observablesCsv(const Trajectory<double>&);
template std::string observablesCsv(const Trajectory<long double>&);
template void writeObservablesCsv(const std::string&, const Trajectory<double>&);
template void writeObservablesCsv(const std::string&, const Trajectory<long double>&);

} // namespace jamscope
