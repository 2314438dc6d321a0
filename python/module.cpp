// rmdf._rmdf: the library's entry points (api/include/rmdf/api/api.hpp) for Python.  Text in, text out
// (JSON); rmdf/__init__.py turns dicts into text and back, and sample arrays into numpy arrays.
// The library's exceptions become rmdf.InputError (field, exit code 3), rmdf.NoInterpolant
// (exit code 4) and rmdf.Error (exit code 1: a bug), classes of rmdf/__init__.py.
#include <cctype>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "rmdf/api/api.hpp"
#include "rmdf/io/export.hpp"
#include "rmdf/reports/html_report.hpp"
#include "rmdf/verify/signature.hpp"

namespace py = pybind11;
using namespace rmdf;

namespace {

api::Options options(const py::dict& d) {
    api::Options o;
    for (const auto& [k, v] : d) {
        const std::string key = py::str(k);
        if (v.is_none()) continue;
        if (key == "arith") o.arith = py::str(v);
        else if (key == "digits") o.digits = v.cast<int>();
        else if (key == "tolerance") o.tolerance = v.cast<double>();
        else if (key == "max_degree") o.max_degree = v.cast<long>();
        else if (key == "parametrization") o.parametrization = py::str(v);
        else if (key == "n") o.samples = v.cast<int>();
        else if (key == "exact_seconds") o.exact_seconds = v.cast<double>();
        else if (key == "duration") o.duration = v.cast<double>();
        else throw Input_error(key, "not an option (arith, digits, tolerance, max_degree, parametrization, n, exact_seconds, duration)");
    }
    return o;
}

/// A library message in the module's spelling: the CLI's options named as the keyword arguments
/// (--max-degree 2 -> max_degree 2), the rest as the library wrote it.
std::string python_spelling(std::string m) {
    static const std::pair<const char*, const char*> names[] = {{"--max-degree", "max_degree"},
                                                                {"--exact-seconds", "exact_seconds"},
                                                                {"--parametrization", "parametrization"},
                                                                {"--tolerance", "tolerance"},
                                                                {"--arith", "arith"},
                                                                {"--format", "format"},
                                                                {"--by", "by"}};
    for (const auto& n : names) {
        const std::string from = n.first;
        for (std::size_t at = m.find(from); at != std::string::npos; at = m.find(from, at)) {
            const std::size_t end = at + from.size();
            if (end < m.size() && (std::isalnum(static_cast<unsigned char>(m[end])) || m[end] == '-')) {
                at = end;
                continue;
            }
            m.replace(at, from.size(), n.second);
            at += std::string(n.second).size();
        }
    }
    return m;
}

api::Warn warner(const py::object& f) {
    if (f.is_none()) return {};
    return [f](const std::string& w) {
        py::gil_scoped_acquire g;
        f(python_spelling(w));
    };
}

py::array_t<double> rows(const std::vector<double>& x) {
    py::array_t<double> a({static_cast<py::ssize_t>(x.size() / 3), static_cast<py::ssize_t>(3)});
    std::copy(x.begin(), x.end(), a.mutable_data());
    return a;
}

py::dict track_dict(const Track_audit& a) { return py::module_::import("json").attr("loads")(track_json(a).dump()); }

/// The library's exceptions as the module's classes (rmdf/__init__.py: Error, InputError, NoInterpolant, ...).
void translate(std::exception_ptr p) {
    auto raise = [](const char* cls, const std::string& msg0, const char* field) {
        const std::string msg = python_spelling(utf8_clean(msg0));  // (a str: a message quoting input cut inside a character would not decode)
        const py::object c = py::module_::import("rmdf").attr(cls);
        const py::object x = field ? c(msg, py::str(utf8_clean(field))) : c(msg);
        PyErr_SetObject(c.ptr(), x.ptr());
    };
    try {
        if (p) std::rethrow_exception(p);
    } catch (const Input_error& e) {
        raise("InputError", e.what(), e.field.c_str());
    } catch (const Signature_error& e) {
        raise("InputError", e.what(), "key");
    } catch (const No_interpolant& e) {
        raise("NoInterpolant", e.what(), nullptr);
    } catch (const Undecided_by_choice& e) {
        raise("UndecidedByChoice", e.what(), nullptr);
    } catch (const Cannot_certify& e) {
        raise("CannotVerify", e.what(), nullptr);
    } catch (const Double_limit& e) {
        raise("DoubleLimit", e.what(), e.field.c_str());
    } catch (const py::error_already_set&) {
        throw;
    } catch (const std::exception& e) {
        raise("Error", std::string("internal error: ") + e.what(), nullptr);
    }
}

}  // namespace

PYBIND11_MODULE(_rmdf, m) {
    m.doc() = "rmdf: rational rotation-minimizing directed frames (the C++ library; use the package rmdf)";
    // the exception classes live in rmdf/__init__.py (Error, InputError, NoInterpolant)
    py::register_exception_translator(&translate);
    m.def("version", &api::version);
    m.def("construct", [](const std::string& text, const py::dict& o, const py::object& warn) {
        const api::Options opt = options(o);
        py::gil_scoped_release r;
        return api::construct(text, opt, warner(warn)).dump();
    });
    m.def("sample_spline", [](const std::string& text, const py::dict& o) {
        const api::Options opt = options(o);
        api::Spline_samples s;
        {
            py::gil_scoped_release r;
            s = api::sample_spline(text, opt);
        }
        auto vec = [](const std::vector<double>& x) {
            py::array_t<double> a(static_cast<py::ssize_t>(x.size()));
            std::copy(x.begin(), x.end(), a.mutable_data());
            return a;
        };
        py::array_t<int> seg(static_cast<py::ssize_t>(s.segment.size()));
        std::copy(s.segment.begin(), s.segment.end(), seg.mutable_data());
        py::dict d;
        d["key_times"] = vec(s.key_time);
        d["time"] = vec(s.time);
        d["segment"] = seg;
        d["t"] = vec(s.t);
        d["position"] = rows(s.position);
        d["o"] = rows(s.o);
        d["u"] = rows(s.u);
        d["v"] = rows(s.v);
        return d;
    });
    m.def("is_spline_text", &api::is_spline_text);
    m.def("sample", [](const std::string& text, const py::dict& o, const py::object& warn) {
        const api::Options opt = options(o);
        std::vector<api::Sampled> s;
        {
            py::gil_scoped_release r;
            s = api::sample_arrays(text, opt, warner(warn));
        }
        py::list out;
        for (const api::Sampled& a : s) {
            py::dict d;
            d["branch"] = std::string(1, a.branch);
            py::array_t<double> t(static_cast<py::ssize_t>(a.t.size()));
            std::copy(a.t.begin(), a.t.end(), t.mutable_data());
            d["t"] = t;
            d["position"] = rows(a.position);
            d["o"] = rows(a.o);
            d["u"] = rows(a.u);
            d["v"] = rows(a.v);
            out.append(d);
        }
        return out;
    });
    m.def("certify", [](const std::string& text, const py::dict& o, const std::string& sign) {
        const api::Options opt = options(o);
        py::gil_scoped_release r;
        return api::certify(text, opt, sign).text;
    });
    m.def("verify", [](const std::string& text, const std::string& trust) {
        Verification v;
        {
            py::gil_scoped_release r;
            v = api::verify(text, trust);
        }
        return verification_json(v).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    });
    m.def("audit", [](const std::string& data, const std::string& curve, const py::dict& o) {
        const api::Options opt = options(o);
        py::gil_scoped_release r;
        return api::audit(data, curve, opt).dump();
    });
    m.def("audit_track_file", [](const std::string& path, const std::string& format, double half_fov, const std::string& camera,
                                 const std::array<double, 3>& t, const std::string& node) {
        Track_audit a;
        {
            py::gil_scoped_release r;
            a = api::audit_track_file(path, format, half_fov, camera, Vec3<double>(t[0], t[1], t[2]), node);
        }
        return track_dict(a);
    });
    m.def("audit_track_bytes", [](const py::bytes& b, const std::string& format, double half_fov, const std::string& camera,
                                  const std::array<double, 3>& t, const std::string& node) {
        const std::string bytes = b;
        Track_audit a;
        {
            py::gil_scoped_release r;
            a = api::audit_track(bytes, format, half_fov, camera, "", Vec3<double>(t[0], t[1], t[2]), node);
        }
        return track_dict(a);
    });
    m.def("export", [](const std::string& text, const py::dict& o, const std::string& format, double fps, double duration, const std::string& by,
                       const std::string& up, const py::object& warn) {
        const api::Options opt = options(o);
        std::string out;
        {
            py::gil_scoped_release r;
            if (format != "gltf" && format != "glb" && format != "csv") throw Input_error("format", "must be gltf, glb or csv");
            out = api::export_bytes(api::keys(text, opt, fps, duration, by, nullptr, warner(warn)), format, up);
        }
        return py::bytes(out);
    });
    m.def("spline", [](const std::string& text, const py::dict& o, const py::object& warn) {
        const api::Options opt = options(o);
        py::gil_scoped_release r;
        return api::spline_json(text, opt, warner(warn)).dump();
    });
    m.def("report", [](const std::string& certificate_text, bool markdown) {
        py::gil_scoped_release r;
        return markdown ? markdown_report(certificate_text) : html_report(certificate_text);
    });
    m.def("markdown_report_files", [](const std::string& certificate_text, const std::string& stem) {
        Markdown_report r;
        {
            py::gil_scoped_release g;
            r = markdown_report_files(certificate_text, stem);
        }
        return py::make_tuple(r.text, r.figures);
    });
    m.def("figure_stem", &figure_stem);
}
