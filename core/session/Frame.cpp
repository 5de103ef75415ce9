#include "session/Frame.hpp"
#include "packing/Interaction.hpp"
#include <cmath>

namespace jamscope {

namespace {

template <class T>
std::size_t heapBytes(const std::vector<T>& v) {
    return v.capacity() * sizeof(T);
}

std::size_t heapBytes(const std::string& s) {
    // Short strings live inside the std::string itself; longer ones own capacity + 1 bytes.
    return s.capacity() > std::string().capacity() ? s.capacity() + 1 : 0;
}

} // namespace

std::size_t frameBytes(const Frame& f) {
    // make_shared puts the frame and its control block (a vtable, two counters) in one block.
    std::size_t bytes = sizeof(Frame) + sizeof(void*) + 2 * sizeof(int);
    bytes += heapBytes(f.strainName) + heapBytes(f.precision);
    for (const auto* v :
         {&f.x, &f.y, &f.diameter, &f.delta, &f.diskPressure, &f.motionX, &f.motionY})
        bytes += heapBytes(*v);
    bytes += heapBytes(f.rattler) + heapBytes(f.contactNumber) + heapBytes(f.contacts);
    bytes += heapBytes(f.events);
    for (const ContactChange& e : f.events)
        bytes += heapBytes(e.added) + heapBytes(e.removed);
    return bytes;
}

namespace {

/// Twice the area of a disk of diameter d: the virial share w of a contact is divided by it so
/// that a disk's pressures sum to -(1/2a_i) sum_j f_ij . r_ij.
double diskArea(double d) {
    const double pi = 3.14159265358979323846;
    return 2 * pi * d * d / 4;
}

template <class Real>
Frame frameOf(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& p,
              const std::vector<Contact<Real>>& contacts, const StateRecord<Real>& r, long index,
              const FrameContent& content) {
    Frame f;
    f.index = index;
    f.protocol = protocol.spec().protocol;
    f.ensemble = protocol.spec().ensemble;
    f.strainName = strainName(f.protocol);
    f.strain = r.strain;
    f.targetPressure = protocol.spec().targetPressure;
    f.precision = toString(precisionOf<Real>());
    f.Lx = double(p.box.Lx);
    f.Ly = double(p.box.Ly);
    f.gamma = double(p.box.gamma);
    f.alpha = double(p.alpha);
    f.eta = double(p.eta);
    const int n = p.size();
    f.x.resize(n);
    f.y.resize(n);
    f.diameter.resize(n);
    f.delta.resize(n);
    f.rattler.assign(r.rattler.begin(), r.rattler.end());
    f.contactNumber.assign(n, 0);
    if (content.diskPressure)
        f.diskPressure.assign(n, 0.0);
    for (int i = 0; i < n; ++i) {
        f.x[i] = double(p.positions[2 * i]);
        f.y[i] = double(p.positions[2 * i + 1]);
        f.diameter[i] = double(p.diameter(i));
        f.delta[i] = double(p.delta[i]);
    }
    const PowerLawRepulsion<Real> v(p.alpha);
    f.contacts.reserve(contacts.size());
    for (const auto& c : contacts) {
        FrameContact fc;
        fc.i = c.pair.i;
        fc.j = c.pair.j;
        fc.n1 = c.pair.n1;
        fc.n2 = c.pair.n2;
        fc.x0 = f.x[c.pair.i];
        fc.y0 = f.y[c.pair.i];
        fc.dx = double(c.d.x());
        fc.dy = double(c.d.y());
        const Real force = -v.evaluate(c.r, c.sigma).ur;
        fc.force = double(force);
        fc.overlap = double(c.overlap());
        fc.backbone = !r.rattler[c.pair.i] && !r.rattler[c.pair.j];
        ++f.contactNumber[c.pair.i];
        ++f.contactNumber[c.pair.j];
        if (content.diskPressure) {
            // Each disk's share of the virial, over its own area.
            const double w = double(force * c.r) / 2;
            f.diskPressure[c.pair.i] += w / diskArea(f.diameter[c.pair.i]);
            f.diskPressure[c.pair.j] += w / diskArea(f.diameter[c.pair.j]);
        }
        f.contacts.push_back(fc);
    }
    if (content.motion && r.motion.size() == 2 * n) {
        f.motionX.resize(n);
        f.motionY.resize(n);
        for (int i = 0; i < n; ++i) {
            f.motionX[i] = double(r.motion[2 * i]);
            f.motionY[i] = double(r.motion[2 * i + 1]);
        }
    }
    f.energy = double(r.energy);
    f.potentialEnergy = double(r.potentialEnergy);
    f.pressure = double(r.pressure);
    f.phi = double(r.phi);
    f.stress = double(r.stress);
    f.modulus = double(r.modulus);
    f.modulusAffine = double(r.modulusAffine);
    f.contactCount = r.contacts;
    f.contactsIso = r.contactsIso;
    f.rattlers = r.rattlers;
    f.z = r.z;
    const int nonRattlers = n - r.rattlers;
    f.zIso = nonRattlers > 0 ? 2.0 * r.contactsIso / nonRattlers : 0.0;
    f.jamming = r.jamming;
    f.stable = r.stable;
    f.gradient = double(r.gradient);
    f.status = r.status;
    return f;
}

} // namespace

template <class Real>
Frame makeFrame(const QuasistaticProtocol<Real>& protocol, const Packing<Real>& p,
                const StateRecord<Real>& r, long index, const FrameContent& content) {
    // The contacts its minimization found, if the protocol still has them (the usual case: the
    // frame of the state just reached); else a search.
    if (const auto known = protocol.knownResponse(p))
        return frameOf(protocol, p, known->network().contacts(), r, index, content);
    return frameOf(protocol, p, contactsAmong(p, findPairs(p, Real(0.05) * p.meanDiameter)), r,
                   index, content);
}

template <class Real>
Frame makeFrame(const QuasistaticProtocol<Real>& protocol, const StateObservation<Real>& o,
                const StateRecord<Real>& r, long index, const FrameContent& content) {
    return frameOf(protocol, o.packing(), o.network().contacts(), r, index, content);
}

template Frame makeFrame(const QuasistaticProtocol<double>&, const Packing<double>&,
                         const StateRecord<double>&, long, const FrameContent&);
template Frame makeFrame(const QuasistaticProtocol<long double>&, const Packing<long double>&,
                         const StateRecord<long double>&, long, const FrameContent&);
template Frame makeFrame(const QuasistaticProtocol<double>&, const StateObservation<double>&,
                         const StateRecord<double>&, long, const FrameContent&);
template Frame makeFrame(const QuasistaticProtocol<long double>&,
                         const StateObservation<long double>&, const StateRecord<long double>&,
                         long, const FrameContent&);

std::vector<double> diskPressures(const Frame& f) {
    if (f.diskPressure.size() == f.x.size())
        return f.diskPressure;
    std::vector<double> out(f.x.size(), 0.0);
    for (const FrameContact& c : f.contacts) {
        const double w = c.force * std::hypot(c.dx, c.dy) / 2;
        out[c.i] += w / diskArea(f.diameter[c.i]);
        out[c.j] += w / diskArea(f.diameter[c.j]);
    }
    return out;
}

double diskPressureOf(const Frame& f, int i) {
    if (f.diskPressure.size() == f.x.size())
        return f.diskPressure[i];
    double sum = 0; // summed as diskPressures does, contact by contact
    for (const FrameContact& c : f.contacts)
        if (c.i == i || c.j == i)
            sum += c.force * std::hypot(c.dx, c.dy) / 2 / diskArea(f.diameter[i]);
    return sum;
}

} // namespace jamscope
