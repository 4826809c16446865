// mrmesh._mrmesh: the pybind11 extension behind the `mrmesh` package (python/mrmesh/__init__.py,
// which checks shapes and types and documents the functions). The work runs without the GIL;
// errors become ValueError (the input or an argument is at fault) or RuntimeError, with the
// CLI's messages.
#include "api/EncoderInput.h"
#include "api/OptionText.h"
#include "codec/decode/Decoder.h"
#include "convert/MeshIO.h"
#include "frontend/Json.h"
#include "frontend/MrmInput.h"
#include "mesh/Error.h"

#include <mrmesh/encoder.h>
#include <mrmesh/version.h>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>

namespace py = pybind11;

namespace mrmesh::python {

namespace {

// Test hook (tests/python/test_threads.py): while set to n > 0, each encode and decode waits,
// without the GIL, until n calls are inside at once (or 10 s pass), and counts the calls that
// met. Only calls that really run concurrently can meet.
struct Rendezvous {
    std::mutex mutex;
    std::condition_variable arrived;
    int expected = 0, inside = 0, met = 0;

    void meet() {
        std::unique_lock lock(mutex);
        if (expected <= 0) return;
        ++inside;
        arrived.notify_all();
        if (arrived.wait_for(lock, std::chrono::seconds(10), [&] { return inside >= expected; })) ++met;
    }
};
Rendezvous rendezvous;

[[noreturn]] void raise(const Error& e) {
    if (e.kind() == ErrorKind::Io) throw std::runtime_error(e.what());
    throw py::value_error(e.what());
}

// Runs f without the GIL; mrmesh::Error becomes the Python exception of its kind.
template <typename F> auto withoutGil(F&& f) {
    try {
        py::gil_scoped_release release;
        rendezvous.meet();
        return f();
    } catch (const Error& e) {
        raise(e);
    }
}

template <typename T> py::array_t<T> ownedArray(std::vector<T>&& values, std::size_t rows) {
    auto* owned = new std::vector<T>(std::move(values));
    py::capsule free(owned, [](void* p) { delete static_cast<std::vector<T>*>(p); });
    return py::array_t<T>({rows, std::size_t(3)}, owned->data(), free);
}

py::tuple encodeArrays(py::array_t<double, py::array::c_style | py::array::forcecast> vertices,
                       py::array_t<std::uint32_t, py::array::c_style> faces, const std::string& eps1,
                       const std::string& eps2, const std::string& wavelet, const std::string& sampling,
                       int maxLevel, const std::string& featureAngle, const std::string& knots,
                       const std::string& name, py::object progress) {
    if (vertices.ndim() != 2 || vertices.shape(1) != 3 || faces.ndim() != 2 || faces.shape(1) != 3)
        throw py::value_error("vertices and faces must be (n, 3) and (m, 3) arrays");
    EncoderOptions options;
    try {
        options.eps1 = parseTolerance(eps1, "eps1");
        options.eps2 = parseTolerance(eps2, "eps2");
        options.wavelet = parseWavelet(wavelet, "wavelet");
        options.sampling = parseSampling(sampling, "sampling");
        options.featureAngleDegrees = parseFeatureAngle(featureAngle, "feature_angle");
        options.fitKnots = parseKnotFitting(knots, "knots");
    } catch (const Error& e) {
        raise(e);
    }
    options.maxLevel = maxLevel;
    options.name = name;
    // The callback runs on this thread, inside encode: it takes the GIL back for Python. A
    // pending signal (Ctrl-C) or an exception of the callback cancels; it is raised below.
    std::optional<py::error_already_set> pythonError;
    options.progress = [&](const std::string& stage) {
        py::gil_scoped_acquire gil;
        try {
            if (PyErr_CheckSignals() != 0) throw py::error_already_set();
            if (!progress.is_none()) {
                py::object go = progress(stage);
                if (!go.is_none() && !go.cast<bool>()) return false;
            }
        } catch (py::error_already_set& e) {
            pythonError.emplace(std::move(e));
            return false;
        }
        return true;
    };
    EncoderResult r = withoutGil([&] {
        return encode(vertices.data(), std::size_t(vertices.shape(0)), faces.data(),
                      std::size_t(faces.shape(0)), options);
    });
    if (pythonError) throw *pythonError;
    switch (r.status) {
    case EncoderStatus::Ok:
        break;
    case EncoderStatus::InvalidArgument:
    case EncoderStatus::InvalidMesh:
        throw py::value_error(r.message);
    case EncoderStatus::OutOfMemory:
        throw std::bad_alloc();
    default:
        throw std::runtime_error(r.message);
    }
    return py::make_tuple(py::bytes(reinterpret_cast<const char*>(r.bytes.data()), r.bytes.size()),
                          encodeStatsJson(r.stats).dump());
}

std::vector<std::uint8_t> copyBytes(const py::buffer& data) {
    const py::buffer_info info = data.request();
    if (info.ndim != 1 || info.itemsize != 1 || (info.strides.size() == 1 && info.strides[0] != 1))
        throw py::value_error("data must be bytes (or a contiguous buffer of bytes)");
    const auto* begin = static_cast<const std::uint8_t*>(info.ptr);
    return std::vector<std::uint8_t>(begin, begin + info.size);
}

py::tuple decodeBytes(const py::buffer& data, std::optional<std::string> tolerance,
                      std::optional<std::uint64_t> faces, std::optional<int> level,
                      std::optional<std::uint64_t> bytes, bool uniform) {
    // A copy: another thread may change a bytearray while this one decodes without the GIL.
    const std::vector<std::uint8_t> input = copyBytes(data);
    std::vector<double> positions;
    std::vector<std::uint32_t> indices;
    const double bound = withoutGil([&] {
        const format::MrmFile file = parseMrmBytes(
            input.data(), std::size_t(std::min<std::uint64_t>(input.size(), bytes.value_or(~0ull))), "data");
        const decode::LodRequest request =
            lodRequest({level, tolerance, faces}, diagonalOf(file.header), "tolerance");
        decode::DecodeOptions options;
        options.adaptive = !uniform;
        decode::LodDecoder decoder;
        prepareLod(decoder, file, request, options, "data");
        positions.resize(3 * decoder.vertexCount());
        indices.resize(3 * decoder.triangleCount());
        decoder.writePositions(positions.data());
        decoder.writeIndices(indices.data());
        return decoder.errorBound();
    });
    const std::size_t vertexCount = positions.size() / 3, triangleCount = indices.size() / 3;
    return py::make_tuple(ownedArray(std::move(positions), vertexCount),
                          ownedArray(std::move(indices), triangleCount), bound);
}

std::string infoJsonText(const py::buffer& data) {
    const std::vector<std::uint8_t> input = copyBytes(data);
    return withoutGil([&] { return infoJson(parseMrmBytes(input.data(), input.size(), "data")).dump(); });
}

py::tuple loadMesh(const std::string& path) {
    std::vector<std::string> warnings;
    EncoderInput input = withoutGil([&] {
        ImportedMesh imported = readMeshFile(path);
        warnings = std::move(imported.warnings);
        return prepareEncoderInput(imported.mesh, path);
    });
    const py::object warn = py::module_::import("warnings").attr("warn");
    for (const std::string& w : warnings) warn(w);
    std::vector<double> positions;
    positions.reserve(3 * input.mesh.positions.size());
    for (const Vec3& p : input.mesh.positions) positions.insert(positions.end(), {p.x, p.y, p.z});
    std::vector<std::uint32_t> indices;
    indices.reserve(3 * input.mesh.triangles.size());
    for (const Triangle& t : input.mesh.triangles) indices.insert(indices.end(), t.begin(), t.end());
    return py::make_tuple(ownedArray(std::move(positions), input.mesh.positions.size()),
                          ownedArray(std::move(indices), input.mesh.triangles.size()));
}

} // namespace

} // namespace mrmesh::python

PYBIND11_MODULE(_mrmesh, m) {
    using namespace mrmesh::python;
    m.doc() = "The extension behind the mrmesh package; use mrmesh.encode, decode, info and load.";
    m.attr("__version__") = MRMESH_VERSION_STRING;
    m.def("encode", &encodeArrays, py::arg("vertices"), py::arg("faces"), py::arg("eps1"), py::arg("eps2"),
          py::arg("wavelet"), py::arg("sampling"), py::arg("max_level"), py::arg("feature_angle"),
          py::arg("knots"), py::arg("name"), py::arg("progress"));
    m.def("decode", &decodeBytes, py::arg("data"), py::arg("tolerance"), py::arg("faces"), py::arg("level"),
          py::arg("bytes"), py::arg("uniform"));
    m.def("info_json", &infoJsonText, py::arg("data"));
    m.def("load", &loadMesh, py::arg("path"));
    m.def("_test_rendezvous", [](int expected) {
        std::lock_guard lock(rendezvous.mutex);
        const int met = rendezvous.met;
        rendezvous.expected = expected;
        rendezvous.inside = rendezvous.met = 0;
        rendezvous.arrived.notify_all();
        return met;
    });
}
