#include "io/LandscapeFileTables.hpp"
#include "landscape/LandscapeAnalysis.hpp"
#include <algorithm>

namespace jamscope::landscapefile {

void writeChecked(hid_t parent, const std::string& name, hid_t type,
                  const std::vector<hsize_t>& dims, const void* data) {
    using namespace hdf5;
    const Dataspace space = makeSpace(dims);
    const PropertyList dcpl = creationProperties(H5P_DATASET_CREATE);
    const hsize_t count = elementCount(dims);
    if (count > 0) {
        check(H5Pset_fletcher32(dcpl), "cannot add a checksum to '" + name + "'");
        const std::size_t rowBytes = std::max<std::size_t>(1, H5Tget_size(type) * count / dims[0]);
        std::vector<hsize_t> chunk = dims;
        chunk[0] = std::clamp<hsize_t>((hsize_t(1) << 20) / rowBytes, 1, dims[0]);
        check(H5Pset_chunk(dcpl, static_cast<int>(chunk.size()), chunk.data()),
              "cannot set the chunks of '" + name + "'");
    }
    const Dataset d(H5Dcreate2(parent, name.c_str(), type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
                    "cannot create dataset '" + name + "'");
    if (count > 0)
        check(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data),
              "cannot write dataset '" + name + "'");
}

void putStrings(hid_t parent, const std::string& name, const std::vector<std::string>& values) {
    std::size_t width = 1;
    for (const auto& v : values)
        width = std::max(width, v.size() + 1);
    std::vector<char> buffer(width * values.size(), '\0');
    for (std::size_t k = 0; k < values.size(); ++k)
        values[k].copy(buffer.data() + k * width, values[k].size());
    writeChecked(parent, name, hdf5::fixedStringType(width), {values.size()}, buffer.data());
}

void putPairs(hid_t parent, const std::string& name, const std::vector<PairImage>& pairs) {
    std::vector<int> flat;
    flat.reserve(4 * pairs.size());
    for (const PairImage& q : pairs)
        flat.insert(flat.end(), {q.i, q.j, q.n1, q.n2});
    putRows(parent, name, flat, 4);
}

void putPairLists(hid_t parent, const std::string& offsetName, const std::string& name,
                  const std::vector<const std::vector<PairImage>*>& lists) {
    std::vector<int> offset{0};
    std::vector<PairImage> all;
    for (const auto* l : lists) {
        all.insert(all.end(), l->begin(), l->end());
        offset.push_back(static_cast<int>(all.size()));
    }
    put(parent, offsetName, offset);
    putPairs(parent, name, all);
}

hdf5::Dataset requireDataset(const Source& s, const std::string& name,
                             const std::vector<hsize_t>& shape, H5T_class_t typeClass) {
    if (!hdf5::exists(s.file, name))
        bad(s.path, "missing dataset '" + name + "'");
    if (hdf5::objectType(s.file, name) != H5O_TYPE_DATASET)
        bad(s.path, "'" + name + "' should be a dataset");
    hdf5::Dataset d = hdf5::openDataset(s.file, name);
    const H5T_class_t c = hdf5::typeClass(d, false);
    const bool numeric =
        typeClass == H5T_FLOAT ? (c == H5T_FLOAT || c == H5T_INTEGER) : c == typeClass;
    if (!numeric)
        bad(s.path, "dataset '" + name + "' should be " +
                        (typeClass == H5T_STRING    ? "of strings"
                         : typeClass == H5T_INTEGER ? "of integers"
                                                    : "numeric"));
    const auto actual = hdf5::datasetShape(d);
    if (actual != shape)
        bad(s.path, "dataset '" + name + "' has shape " + hdf5::shapeString(actual) +
                        ", expected " + hdf5::shapeString(shape));
    const hdf5::Datatype type(H5Dget_type(d), "cannot get the type of '" + name + "'");
    const double bytes = double(hdf5::elementCount(shape)) * double(H5Tget_size(type));
    if (bytes > 0 && double(H5Dget_storage_size(d)) < bytes)
        bad(s.path, "dataset '" + name + "' of shape " + hdf5::shapeString(shape) +
                        " is not stored in the file (truncated or damaged)");
    return d;
}

std::vector<std::string> getStrings(const Source& s, const std::string& name, hsize_t count) {
    using namespace hdf5;
    const Dataset d = requireDataset(s, name, {count}, H5T_STRING);
    const Datatype fileType(H5Dget_type(d), "cannot get the type of '" + name + "'");
    if (H5Tis_variable_str(fileType) != 0)
        bad(s.path, "dataset '" + name + "' should hold fixed-length strings");
    const std::size_t width = H5Tget_size(fileType);
    const Datatype memType = fixedStringType(width);
    std::vector<char> buffer(width * count, '\0');
    if (count > 0)
        check(H5Dread(d, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, buffer.data()),
              "cannot read dataset '" + name + "'");
    std::vector<std::string> out;
    for (std::size_t k = 0; k < count; ++k) {
        const char* p = buffer.data() + k * width;
        out.emplace_back(p, std::find(p, p + width, '\0') - p);
    }
    return out;
}

hsize_t sizeOf(const Source& s, long long v, const std::string& what) {
    if (v < 0)
        bad(s.path, what + " is negative");
    return static_cast<hsize_t>(v);
}

hsize_t checkOffsets(const Source& s, const std::vector<int>& offset, const std::string& name) {
    if (offset.empty() || offset.front() != 0)
        bad(s.path, "'" + name + "' must start at 0");
    for (std::size_t k = 1; k < offset.size(); ++k)
        if (offset[k] < offset[k - 1])
            bad(s.path, "'" + name + "' decreases at entry " + std::to_string(k));
    return sizeOf(s, offset.back(), name);
}

std::vector<std::vector<PairImage>> getPairLists(const Source& s, const std::string& offsetName,
                                                 const std::string& name, hsize_t lists, int n) {
    const auto offset = get<int>(s, offsetName, {lists + 1});
    const hsize_t total = checkOffsets(s, offset, offsetName);
    const auto flat = get<int>(s, name, {total, 4});
    std::vector<std::vector<PairImage>> out(lists);
    for (hsize_t l = 0; l < lists; ++l)
        for (int k = offset[l]; k < offset[l + 1]; ++k) {
            const PairImage q{flat[4 * k], flat[4 * k + 1], flat[4 * k + 2], flat[4 * k + 3]};
            if (q.i < 0 || q.j <= q.i || q.j >= n)
                bad(s.path, "'" + name + "' entry " + std::to_string(k) +
                                " is not a pair of disks 0 <= i < j < N");
            out[l].push_back(q);
        }
    for (auto& l : out)
        if (!std::is_sorted(l.begin(), l.end()))
            bad(s.path, "the pairs of a list in '" + name + "' are not sorted");
    return out;
}

hsize_t tableLength(const Source& s, const std::string& name) {
    if (!hdf5::exists(s.file, name))
        bad(s.path, "missing dataset '" + name + "'");
    const auto shape = hdf5::datasetShape(hdf5::openDataset(s.file, name));
    if (shape.size() != 1)
        bad(s.path, "dataset '" + name + "' should be one-dimensional");
    return shape[0];
}

Table table(const Source& s, const std::string& group, const std::string& lengthFrom) {
    const std::string g = std::string(kRoot) + "/" + group + "/";
    return {s, g, tableLength(s, g + lengthFrom)};
}

void checkFamily(const Source& s, int f, int families, const std::string& where) {
    if (f < kUnjammed || f >= families)
        bad(s.path, where + " refers to family " + std::to_string(f) + ", not in the file");
}

} // namespace jamscope::landscapefile
