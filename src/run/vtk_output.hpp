// vtk_output.hpp -- the snapshots for ParaView (vtk=true): snap_NNNN.vtp beside each text
// snapshot, and snapshots.pvd, the collection that gives ParaView each snapshot's time.
//
// A snapshot is a VTK XML PolyData file: the positions as points (z = 0 below 3-D), one vertex
// per particle, and every snapshot field as point data in binary (raw, appended after the XML
// header; the machine's byte order, declared in the header): a scalar field as one array, a
// vector as a 3-component vector (v, not v_x, v_y, v_z: ParaView draws glyphs from it), the
// deviatoric stress as a 9-component tensor S with sqrt_J2 beside it. The snapshot's time is
// its field data TimeValue. ParaView's collection format (.pvd) reads only the XML flavours of
// VTK, which is why the snapshots are .vtp and not the legacy .vtk; the data are raw, not
// base64, so that a file is the doubles themselves, 8 bytes a value.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>
#include <type_traits>
#include <vector>

#include "core/io.hpp"
#include "core/particles.hpp"
#include "core/vectors.hpp"
#include "physics/strength.hpp"  // second_invariant

namespace shatter {

// One array of the point data: its name, components per particle and values, particle by
// particle.
struct VtkArray {
    std::string name;
    int components = 1;
    std::vector<double> values;
};

// The arrays of the snapshot fields (not x, which is the points), in the snapshot's order.
template <int D>
std::vector<VtkArray> vtk_point_arrays(const Particles<D>& p) {
    std::vector<VtkArray> arrays;
    p.for_each_field([&](const FieldSpec& s, const auto& field, const auto&...) {
        if (!s.snapshot || !s.on || std::string(s.name) == "x") return;
        using T = typename std::decay_t<decltype(field)>::value_type;
        VtkArray a{s.name, 1, {}};
        if constexpr (std::is_arithmetic_v<T>) {
            for (const T& value : field) a.values.push_back(static_cast<double>(value));
        } else if constexpr (std::is_same_v<T, Tensor3>) {
            a.components = 9;
            VtkArray invariant{"sqrt_J2", 1, {}};
            for (const Tensor3& S : field) {
                for (int r = 0; r < 3; ++r) {
                    for (int c = 0; c < 3; ++c) a.values.push_back(S(r, c));
                }
                invariant.values.push_back(std::sqrt(second_invariant(S)));
            }
            arrays.push_back(std::move(a));
            arrays.push_back(std::move(invariant));
            return;
        } else {
            a.components = 3;
            for (const auto& v : field) {
                for (int d = 0; d < 3; ++d) a.values.push_back(d < D ? v[d] : 0.0);
            }
        }
        arrays.push_back(std::move(a));
    });
    return arrays;
}

// The appended data block of one array: its size in bytes (UInt64), then the raw values.
template <class T>
void append_block(std::string& data, const std::vector<T>& values) {
    const std::uint64_t bytes = values.size() * sizeof(T);
    data.append(reinterpret_cast<const char*>(&bytes), sizeof bytes);
    data.append(reinterpret_cast<const char*>(values.data()), bytes);
}

template <int D>
void write_vtk_snapshot(const std::string& path, const Particles<D>& p, double time) {
    const std::size_t n = p.size();
    std::vector<double> points(3 * n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        for (int d = 0; d < D; ++d) points[3 * i + d] = p.x[i][d];
    }
    std::vector<std::int64_t> vertices(n), offsets(n);
    for (std::size_t i = 0; i < n; ++i) {
        vertices[i] = static_cast<std::int64_t>(i);
        offsets[i] = static_cast<std::int64_t>(i + 1);
    }
    const std::vector<VtkArray> arrays = vtk_point_arrays(p);

    std::string data;  // the appended blocks, in the order the header names them
    char line[512];
    std::string xml = "<?xml version=\"1.0\"?>\n";  // (not the problem's name: "--" may not be in a comment)
    std::snprintf(line, sizeof line,
                  "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"%s\" header_type=\"UInt64\">\n"
                  "<PolyData>\n<FieldData>\n<DataArray type=\"Float64\" Name=\"TimeValue\" "
                  "NumberOfTuples=\"1\" format=\"ascii\">%.17g</DataArray>\n</FieldData>\n"
                  "<Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\" NumberOfLines=\"0\" "
                  "NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n<PointData>\n",
                  std::endian::native == std::endian::little ? "LittleEndian" : "BigEndian", time, n, n);
    xml += line;
    for (const VtkArray& a : arrays) {
        std::snprintf(line, sizeof line,
                      "<DataArray type=\"Float64\" Name=\"%s\" NumberOfComponents=\"%d\" format=\"appended\" "
                      "offset=\"%zu\"/>\n",
                      a.name.c_str(), a.components, data.size());
        xml += line;
        append_block(data, a.values);
    }
    std::snprintf(line, sizeof line,
                  "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
                  "format=\"appended\" offset=\"%zu\"/>\n</Points>\n",
                  data.size());
    xml += line;
    append_block(data, points);
    std::snprintf(line, sizeof line,
                  "<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"appended\" offset=\"%zu\"/>\n",
                  data.size());
    xml += line;
    append_block(data, vertices);
    std::snprintf(line, sizeof line,
                  "<DataArray type=\"Int64\" Name=\"offsets\" format=\"appended\" offset=\"%zu\"/>\n</Verts>\n",
                  data.size());
    xml += line;
    append_block(data, offsets);
    xml += "</Piece>\n</PolyData>\n<AppendedData encoding=\"raw\">\n_";

    AtomicFile file(path);
    file.stream() << xml;
    file.stream().write(data.data(), static_cast<std::streamsize>(data.size()));
    file.stream() << "\n</AppendedData>\n</VTKFile>\n";
    file.commit();
}

// The time written in a snapshot's TimeValue; NaN if there is no such file or it has none.
inline double vtk_snapshot_time(const std::string& path) {
    std::ifstream in(path);
    std::string text(2048, '\0');
    in.read(text.data(), static_cast<std::streamsize>(text.size()));
    const std::size_t at = text.find("Name=\"TimeValue\"");
    const std::size_t open = at == std::string::npos ? at : text.find('>', at);
    return open == std::string::npos ? std::nan("") : std::strtod(text.c_str() + open + 1, nullptr);
}

// A snapshot of the VTK series: its number and its time.
struct VtkEntry {
    int number;
    double time;
};

// The series a restarted run continues: the snapshots 0 ... count-1 found in `dir` with their
// times, read once (a run written without vtk=true has none).
inline std::vector<VtkEntry> earlier_vtk_snapshots(const std::string& dir, int count) {
    std::vector<VtkEntry> series;
    for (int k = 0; k < count; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "/snap_%04d.vtp", k);
        const double t = vtk_snapshot_time(dir + name);
        if (!std::isnan(t)) series.push_back({k, t});
    }
    return series;
}

// snapshots.pvd: every snapshot of the series with its time, rewritten whole at every snapshot.
inline void write_vtk_collection(const std::string& dir, const std::vector<VtkEntry>& series) {
    std::string xml = "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
    char line[256];
    for (const VtkEntry& e : series) {
        std::snprintf(line, sizeof line, "<DataSet timestep=\"%.17g\" part=\"0\" file=\"snap_%04d.vtp\"/>\n", e.time,
                      e.number);
        xml += line;
    }
    xml += "</Collection>\n</VTKFile>\n";
    write_file_atomically(dir + "/snapshots.pvd", xml);
}

}  // namespace shatter
