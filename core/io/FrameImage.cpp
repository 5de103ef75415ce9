#include "io/FrameImage.hpp"
#include "Error.hpp"
#include "io/H5mdCommon.hpp"
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <type_traits>
#include <utility>

namespace jamscope {

namespace {

using namespace hdf5;

const char* const kFormat = "jamscope-frame";
constexpr int kVersion = 1;

/// HDF5 keeps global state (open files by name, the error stack settings): one thread at a time.
std::mutex& hdf5Mutex() {
    static std::mutex m;
    return m;
}

// ---- the fields: one table for writing and reading, so the two cannot drift apart ------------

std::vector<std::pair<const char*, double Frame::*>> doubleFields() {
    return {{"strain", &Frame::strain},
            {"target_pressure", &Frame::targetPressure},
            {"Lx", &Frame::Lx},
            {"Ly", &Frame::Ly},
            {"gamma", &Frame::gamma},
            {"alpha", &Frame::alpha},
            {"eta", &Frame::eta},
            {"energy", &Frame::energy},
            {"potential_energy", &Frame::potentialEnergy},
            {"pressure", &Frame::pressure},
            {"phi", &Frame::phi},
            {"stress", &Frame::stress},
            {"modulus", &Frame::modulus},
            {"modulus_affine", &Frame::modulusAffine},
            {"z", &Frame::z},
            {"z_iso", &Frame::zIso},
            {"gradient", &Frame::gradient}};
}

std::vector<std::pair<const char*, int Frame::*>> intFields() {
    return {{"contact_count", &Frame::contactCount},
            {"contacts_iso", &Frame::contactsIso},
            {"rattlers", &Frame::rattlers}};
}

std::vector<std::pair<const char*, std::vector<double> Frame::*>> doubleArrays() {
    return {{"x", &Frame::x},
            {"y", &Frame::y},
            {"diameter", &Frame::diameter},
            {"delta", &Frame::delta},
            {"disk_pressure", &Frame::diskPressure},
            {"motion_x", &Frame::motionX},
            {"motion_y", &Frame::motionY}};
}

/// An event without its pair lists, whose lengths it records: a fixed-size row of "events".
struct EventRow {
    double strain = 0, bracketLow = 0, bracketHigh = 0;
    int type = 0;
    double dEnergy = 0, dModulus = 0, displacementExcess = 0;
    int stepIndex = 0;
    int added = 0, removed = 0;
    int jamming = 0;
};

static_assert(std::is_standard_layout_v<FrameContact> && std::is_standard_layout_v<PairImage>,
              "the compound types below use offsetof");
static_assert(sizeof(hbool_t) == sizeof(bool), "FrameContact::backbone is stored as an hbool_t");

struct Member {
    const char* name;
    std::size_t offset;
    hid_t type;
};

Datatype compound(std::size_t size, const std::vector<Member>& members) {
    Datatype t(H5Tcreate(H5T_COMPOUND, size), "cannot create a compound type");
    for (const Member& m : members)
        check(H5Tinsert(t, m.name, m.offset, m.type),
              std::string("cannot add member '") + m.name + "'");
    return t;
}

Datatype contactType() {
    using C = FrameContact;
    return compound(sizeof(C), {{"i", offsetof(C, i), H5T_NATIVE_INT},
                                {"j", offsetof(C, j), H5T_NATIVE_INT},
                                {"n1", offsetof(C, n1), H5T_NATIVE_INT},
                                {"n2", offsetof(C, n2), H5T_NATIVE_INT},
                                {"x0", offsetof(C, x0), H5T_NATIVE_DOUBLE},
                                {"y0", offsetof(C, y0), H5T_NATIVE_DOUBLE},
                                {"dx", offsetof(C, dx), H5T_NATIVE_DOUBLE},
                                {"dy", offsetof(C, dy), H5T_NATIVE_DOUBLE},
                                {"force", offsetof(C, force), H5T_NATIVE_DOUBLE},
                                {"overlap", offsetof(C, overlap), H5T_NATIVE_DOUBLE},
                                {"backbone", offsetof(C, backbone), H5T_NATIVE_HBOOL}});
}

Datatype eventType() {
    using E = EventRow;
    return compound(sizeof(E),
                    {{"strain", offsetof(E, strain), H5T_NATIVE_DOUBLE},
                     {"bracket_low", offsetof(E, bracketLow), H5T_NATIVE_DOUBLE},
                     {"bracket_high", offsetof(E, bracketHigh), H5T_NATIVE_DOUBLE},
                     {"type", offsetof(E, type), H5T_NATIVE_INT},
                     {"d_energy", offsetof(E, dEnergy), H5T_NATIVE_DOUBLE},
                     {"d_modulus", offsetof(E, dModulus), H5T_NATIVE_DOUBLE},
                     {"displacement_excess", offsetof(E, displacementExcess), H5T_NATIVE_DOUBLE},
                     {"step_index", offsetof(E, stepIndex), H5T_NATIVE_INT},
                     {"added", offsetof(E, added), H5T_NATIVE_INT},
                     {"removed", offsetof(E, removed), H5T_NATIVE_INT},
                     {"jamming", offsetof(E, jamming), H5T_NATIVE_INT}});
}

Datatype pairType() {
    using P = PairImage;
    return compound(sizeof(P), {{"i", offsetof(P, i), H5T_NATIVE_INT},
                                {"j", offsetof(P, j), H5T_NATIVE_INT},
                                {"n1", offsetof(P, n1), H5T_NATIVE_INT},
                                {"n2", offsetof(P, n2), H5T_NATIVE_INT}});
}

// ---- writing ---------------------------------------------------------------------------------

void writeScalar(hid_t obj, const std::string& name, hid_t type, const void* value) {
    const Dataspace space = makeSpace({});
    const Attribute a(H5Acreate2(obj, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT),
                      "cannot create attribute '" + name + "'");
    check(H5Awrite(a, type, value), "cannot write attribute '" + name + "'");
}

/// A 1-D dataset of values (memType describes one element in memory). A compound is stored
/// packed, so the padding bytes of a struct never reach the image.
template <class T>
void writeArray(hid_t file, const std::string& name, hid_t memType, const std::vector<T>& values) {
    const Datatype fileType(H5Tcopy(memType), "cannot copy the type of '" + name + "'");
    if (H5Tget_class(memType) == H5T_COMPOUND)
        check(H5Tpack(fileType), "cannot pack the type of '" + name + "'");
    const Dataspace space = makeSpace({values.size()});
    const PropertyList dcpl = creationProperties(H5P_DATASET_CREATE);
    const Dataset d(H5Dcreate2(file, name.c_str(), fileType, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                    "cannot create dataset '" + name + "'");
    if (!values.empty())
        check(H5Dwrite(d, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              "cannot write dataset '" + name + "'");
}

void writeEvents(hid_t file, const std::vector<ContactChange>& events) {
    std::vector<EventRow> rows;
    std::vector<PairImage> added, removed;
    for (const ContactChange& e : events) {
        rows.push_back({e.strain, e.bracketLow, e.bracketHigh, static_cast<int>(e.type), e.dEnergy,
                        e.dModulus, e.displacementExcess, e.stepIndex,
                        static_cast<int>(e.added.size()), static_cast<int>(e.removed.size()),
                        static_cast<int>(e.jamming)});
        added.insert(added.end(), e.added.begin(), e.added.end());
        removed.insert(removed.end(), e.removed.begin(), e.removed.end());
    }
    writeArray(file, "events", eventType(), rows);
    writeArray(file, "event_added", pairType(), added);
    writeArray(file, "event_removed", pairType(), removed);
}

void writeFrame(hid_t file, const Frame& f) {
    writeStringAttribute(file, "format", kFormat);
    writeScalar(file, "version", H5T_NATIVE_INT, &kVersion);
    const std::int64_t index = f.index;
    writeScalar(file, "index", H5T_NATIVE_INT64, &index);
    writeStringAttribute(file, "strain_name", f.strainName);
    writeStringAttribute(file, "precision", f.precision);
    const int enums[5] = {static_cast<int>(f.protocol), static_cast<int>(f.ensemble),
                          static_cast<int>(f.jamming), static_cast<int>(f.status), f.stable};
    const char* enumNames[5] = {"protocol", "ensemble", "jamming", "status", "stable"};
    for (int k = 0; k < 5; ++k)
        writeScalar(file, enumNames[k], H5T_NATIVE_INT, &enums[k]);
    for (const auto& [name, member] : doubleFields())
        writeScalar(file, name, H5T_NATIVE_DOUBLE, &(f.*member));
    for (const auto& [name, member] : intFields())
        writeScalar(file, name, H5T_NATIVE_INT, &(f.*member));
    for (const auto& [name, member] : doubleArrays())
        writeArray(file, name, H5T_NATIVE_DOUBLE, f.*member);
    writeArray(file, "rattler", H5T_NATIVE_CHAR, f.rattler);
    writeArray(file, "contact_number", H5T_NATIVE_INT, f.contactNumber);
    writeArray(file, "contacts", contactType(), f.contacts);
    writeEvents(file, f.events);
}

// ---- reading ---------------------------------------------------------------------------------

Attribute requireAttribute(hid_t obj, const std::string& name) {
    if (!hasAttribute(obj, name))
        throw Error("missing attribute '" + name + "'");
    Attribute a = openAttribute(obj, name);
    if (!attributeShape(a).empty())
        throw Error("attribute '" + name + "' should be a scalar");
    return a;
}

template <class T>
T readScalar(hid_t obj, const std::string& name, hid_t type) {
    T value{};
    check(H5Aread(requireAttribute(obj, name), type, &value),
          "cannot read attribute '" + name + "'");
    return value;
}

/// A fixed-length string, exactly as written (readStringAttribute would drop trailing blanks).
std::string readString(hid_t obj, const std::string& name) {
    const Attribute a = requireAttribute(obj, name);
    const Datatype fileType(H5Aget_type(a), "cannot get the type of '" + name + "'");
    if (H5Tget_class(fileType) != H5T_STRING || H5Tis_variable_str(fileType) != 0)
        throw Error("attribute '" + name + "' should be a fixed-length string");
    const std::size_t width = H5Tget_size(fileType);
    const Datatype memType = fixedStringType(width);
    std::string buffer(width, '\0');
    check(H5Aread(a, memType, buffer.data()), "cannot read attribute '" + name + "'");
    return buffer.substr(0, buffer.find('\0'));
}

/// An enumerator stored as its position; last is the type's last enumerator.
template <class E>
E readEnum(hid_t obj, const std::string& name, E last) {
    const int v = readScalar<int>(obj, name, H5T_NATIVE_INT);
    if (v < 0 || v > static_cast<int>(last))
        throw Error("attribute '" + name + "' = " + std::to_string(v) + " is out of range");
    return static_cast<E>(v);
}

/// A compound dataset must have every member of memType: HDF5 would leave a missing one as it was.
void requireMembers(hid_t dataset, hid_t memType, const std::string& name) {
    const Datatype fileType(H5Dget_type(dataset), "cannot get the type of '" + name + "'");
    if (H5Tget_class(fileType) != H5T_COMPOUND)
        throw Error("dataset '" + name + "' should be a compound");
    const int members = H5Tget_nmembers(memType);
    for (int k = 0; k < members; ++k) {
        char* raw = H5Tget_member_name(memType, static_cast<unsigned>(k));
        const std::string member = raw ? raw : "";
        H5free_memory(raw);
        if (H5Tget_member_index(fileType, member.c_str()) < 0) {
            H5Eclear2(H5E_DEFAULT);
            throw Error("dataset '" + name + "' has no member '" + member + "'");
        }
    }
}

template <class T>
std::vector<T> readArray(hid_t file, const std::string& name, hid_t memType) {
    if (!exists(file, name))
        throw Error("missing dataset '" + name + "'");
    const Dataset d = openDataset(file, name);
    const std::vector<hsize_t> shape = datasetShape(d);
    if (shape.size() != 1)
        throw Error("dataset '" + name + "' has shape " + shapeString(shape) + ", expected 1-D");
    if (H5Tget_class(memType) == H5T_COMPOUND)
        requireMembers(d, memType, name);
    std::vector<T> values(shape[0]);
    if (!values.empty())
        check(H5Dread(d, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
              "cannot read dataset '" + name + "'");
    return values;
}

std::vector<ContactChange> readEvents(hid_t file) {
    const auto rows = readArray<EventRow>(file, "events", eventType());
    const auto added = readArray<PairImage>(file, "event_added", pairType());
    const auto removed = readArray<PairImage>(file, "event_removed", pairType());
    std::vector<ContactChange> events;
    std::size_t a = 0, r = 0;
    for (const EventRow& row : rows) {
        if (row.type < 0 || row.type > static_cast<int>(ChangeType::Jump))
            throw Error("events: type " + std::to_string(row.type) + " is out of range");
        if (row.jamming < 0 || row.jamming > static_cast<int>(JammingChange::Unjamming))
            throw Error("events: jamming " + std::to_string(row.jamming) + " is out of range");
        if (row.added < 0 || row.removed < 0 || added.size() - a < std::size_t(row.added) ||
            removed.size() - r < std::size_t(row.removed))
            throw Error("events: the pair counts do not match event_added and event_removed");
        ContactChange e;
        e.strain = row.strain;
        e.bracketLow = row.bracketLow;
        e.bracketHigh = row.bracketHigh;
        e.type = static_cast<ChangeType>(row.type);
        e.jamming = static_cast<JammingChange>(row.jamming);
        e.dEnergy = row.dEnergy;
        e.dModulus = row.dModulus;
        e.displacementExcess = row.displacementExcess;
        e.stepIndex = row.stepIndex;
        e.added.assign(added.begin() + a, added.begin() + a + row.added);
        e.removed.assign(removed.begin() + r, removed.begin() + r + row.removed);
        a += row.added;
        r += row.removed;
        events.push_back(std::move(e));
    }
    if (a != added.size() || r != removed.size())
        throw Error("events: event_added or event_removed has pairs of no event");
    return events;
}

Frame readFrame(hid_t file) {
    if (readString(file, "format") != kFormat)
        throw Error("attribute 'format' is not '" + std::string(kFormat) + "'");
    const int version = readScalar<int>(file, "version", H5T_NATIVE_INT);
    if (version != kVersion)
        throw Error("version " + std::to_string(version) + " is not supported");
    Frame f;
    f.index = static_cast<long>(readScalar<std::int64_t>(file, "index", H5T_NATIVE_INT64));
    f.strainName = readString(file, "strain_name");
    f.precision = readString(file, "precision");
    f.protocol = readEnum(file, "protocol", Protocol::Compression);
    f.ensemble = readEnum(file, "ensemble", Ensemble::FixedPressure);
    f.jamming = readEnum(file, "jamming", Jamming::Hyperstatic);
    f.status = readEnum(file, "status", MinimizationStatus::Unstable);
    f.stable = readEnum(file, "stable", 1) != 0;
    for (const auto& [name, member] : doubleFields())
        f.*member = readScalar<double>(file, name, H5T_NATIVE_DOUBLE);
    for (const auto& [name, member] : intFields())
        f.*member = readScalar<int>(file, name, H5T_NATIVE_INT);
    for (const auto& [name, member] : doubleArrays())
        f.*member = readArray<double>(file, name, H5T_NATIVE_DOUBLE);
    f.rattler = readArray<char>(file, "rattler", H5T_NATIVE_CHAR);
    f.contactNumber = readArray<int>(file, "contact_number", H5T_NATIVE_INT);
    f.contacts = readArray<FrameContact>(file, "contacts", contactType());
    f.events = readEvents(file);
    return f;
}

File openImage(std::string_view image) {
    const PropertyList fapl(H5Pcreate(H5P_FILE_ACCESS), "cannot create file access properties");
    check(H5Pset_fapl_core(fapl, 1 << 16, 0), "cannot select the in-memory driver");
    // HDF5 copies the image; it does not write to it.
    check(H5Pset_file_image(fapl, const_cast<char*>(image.data()), image.size()),
          "cannot hand the image to HDF5");
    return File(H5Fopen("jamscope-frame-read", H5F_ACC_RDONLY, fapl), "cannot open the image");
}

} // namespace

std::string frameImage(const Frame& frame) {
    const std::lock_guard<std::mutex> lock(hdf5Mutex());
    const QuietErrors quiet;
    try {
        File file = h5md::createInMemory("jamscope-frame-image", frameBytes(frame) + (1 << 16));
        writeFrame(file, frame);
        return h5md::takeImage(file);
    } catch (const Error& e) {
        throw IoError("cannot store frame " + std::to_string(frame.index) +
                      " in HDF5: " + e.what());
    }
}

Frame readFrameImage(std::string_view image) {
    const std::lock_guard<std::mutex> lock(hdf5Mutex());
    const QuietErrors quiet;
    try {
        return readFrame(openImage(image));
    } catch (const Error& e) {
        throw BadInput(std::string("not a Jamscope frame image: ") + e.what());
    }
}

} // namespace jamscope
