// glTF 2.0 through tinygltf (Debian libtinygltf-dev): the camera track of a .gltf (embedded or
// separate buffers) or .glb file, composed through the camera's animated parents, and the
// export of a motion as .gltf or .glb.
//
// File access is ours, not tinygltf's default: its default ExpandFilePath runs wordexp() on
// URIs from the file (shell expansion), so a buffer URI is only ever a relative path inside
// the file's directory, read with a size limit.
#include <string_view>
#include <sys/stat.h>
#include <tiny_gltf.h>

#include <algorithm>
#include <tuple>
#include <utility>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "rmdf/numeric/errors.hpp"
#include "rmdf/input/input.hpp"
#include "rmdf/input/json_shape.hpp"
#include "rmdf/io/export.hpp"
#include "rmdf/io/track.hpp"
#include "rmdf/platform/output.hpp"

namespace rmdf {

namespace {

using V = Vec3<double>;
using Q = Quat<double>;

constexpr std::size_t max_buffer_bytes = std::size_t(1) << 28;

// (every path "exists" to tinygltf: read_whole_file decides and says why, where tinygltf said "File not found" of a
// file that is there and refused, an absolute or ../ URI)
bool file_exists(const std::string&, void*) { return true; }
std::string expand_path(const std::string& path, void*) { return path; }  // no shell expansion
bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* base) {
    const std::string& dir = *static_cast<const std::string*>(base);
    const bool inside = !dir.empty() && path.compare(0, dir.size(), dir) == 0;
    const std::string rel = inside ? path.substr(dir.size()) : path;
    const std::string shown = utf8_prefix(rel, 80);
    if (rel.find('\0') != std::string::npos) {  // (a decoded %00: the file's name stopped there, and that file was read)
        *err = "buffer URI '" + shown + "' holds a NUL byte";
        return false;
    }
    if (rel.find("://") != std::string::npos || rel.compare(0, 5, "data:") == 0 || rel.compare(0, 1, "~") == 0) {
        *err = "buffer URI '" + shown + "' is a URL or a home path: rmdf reads only relative paths inside the file's directory (or data: base64)";
        return false;
    }
    if (rel.empty() || rel[0] == '/' || rel.find("..") != std::string::npos) {
        *err = "buffer URI '" + shown + "' is not a relative path inside the file's directory";
        return false;
    }
    // a regular file inside the directory, links resolved (a FIFO blocked for ever; a link to /etc/hostname was read
    // and its size told; a folder was "larger than 256 MiB": the sixteenth red team's T8, C3b)
    const std::string real_dir = real_path(dir.empty() ? "." : dir), real_file = real_path(path);
    struct stat st {};
    if (!inside || real_file.empty() || stat(real_file.c_str(), &st) != 0) {
        const std::size_t slash = rel.find_last_of('/');
        *err = "the buffer file '" + utf8_prefix(slash == std::string::npos ? rel : rel.substr(slash + 1), 80) +
               "' is missing (it must lie in the glTF file's folder)";
        return false;
    }
    if (real_dir.empty() || real_file.compare(0, real_dir.size() + 1, real_dir + "/") != 0) {
        *err = "buffer file '" + shown + "' is a link to a file outside the file's directory";
        return false;
    }
    if (!S_ISREG(st.st_mode)) {
        *err = "buffer file '" + shown + "' is not a regular file (" +
               (S_ISDIR(st.st_mode)    ? "a directory"
                : S_ISFIFO(st.st_mode) ? "a FIFO"
                                       : "a device or socket") +
               ")";
        return false;
    }
    if (static_cast<std::size_t>(st.st_size) > max_buffer_bytes) {
        *err = "buffer file '" + shown + "' is larger than 256 MiB";
        return false;
    }
    std::ifstream in(real_file, std::ios::binary);
    if (!in) {
        *err = "buffer file '" + shown + "' cannot be read";
        return false;
    }
    out->resize(static_cast<std::size_t>(st.st_size));
    in.read(reinterpret_cast<char*>(out->data()), static_cast<std::streamsize>(st.st_size));
    return static_cast<bool>(in);
}
bool write_nothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    *err = "rmdf writes no files through tinygltf";
    return false;
}
bool skip_image(tinygltf::Image*, const int, std::string*, std::string*, int, int, const unsigned char*, int, void*) { return true; }

std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    while (!s.empty() && s.back() == ' ') s.pop_back();
    return s;
}

/// What a glTF's JSON may hold before tinygltf reads it: tinygltf reads it as a document of about 100 bytes a
/// value and a few kilobytes an object (a material, a mesh), recursing into nested values.  The fourteenth and
/// fifteenth red teams: 21 million empty arrays in an ignored "extras" took 2 GB; a million empty materials `{}`
/// 3.4 GB; extras nested 100,000 deep crashed it (stack).
constexpr Json_limits gltf_json_limits{
    std::size_t(1) << 20, std::size_t(1) << 17,
    64};  ///< (a scene of 100,000 nodes holds fewer objects; 4,194,304 values in 131,000 objects of extras took 1.35 GB: the eighteenth red team's G1)

/// The members tinygltf reads as an `int` index (glTF 2.0's glTFid: an integer from 0): a value of 2^32 there was
/// read as 0 and a string or 1.5 dropped, so node 4294967296 animated node 0 (the fifteenth red team's T5).  Sizes
/// (byteOffset, byteLength, byteStride, count) are size_t and have named checks of their own after loading.
bool is_index_member(const std::string& k) {
    static const char* const names[] = {"buffer", "bufferView", "camera", "children", "indices", "input",  "inverseBindMatrices",
                                        "joints", "material",   "mesh",   "node",     "nodes",   "output", "sampler",
                                        "scene",  "skeleton",   "skin",   "source",   "index"};
    return std::any_of(std::begin(names), std::end(names), [&](const char* n) { return k == n; });
}

/// The members tinygltf reads as a size_t (a byte offset, length, stride or a count): a string, 200.0, -200 or
/// 2^64 + 200 there was read as 0 and the track measured from other bytes (the sixteenth red team's T5c).
bool is_size_member(const std::string& k) { return k == "byteOffset" || k == "byteLength" || k == "byteStride" || k == "count"; }
/// The members that hold numbers only (a node's transform, a morph's weights): tinygltf dropped a transform of
/// one string element, measuring the node as unmoved.
bool is_number_array_member(const std::string& k) { return k == "translation" || k == "rotation" || k == "scale" || k == "matrix" || k == "weights"; }

/// Counts the values, objects and depth of a JSON text without keeping them (stops at the first past a limit), and
/// notes the first index, size or transform member (outside extras and extensions) that holds a value of another kind.
struct Gltf_json_check : nlohmann::json_sax<nlohmann::json> {
    struct Level {
        bool object;
        std::string key;        ///< (an object's current member)
        std::size_t index = 0;  ///< (an array's current element)
    };
    std::vector<Level> path;
    Json_shape shape{gltf_json_limits};
    std::size_t free_from = SIZE_MAX;  ///< (the level of extras/extensions)
    std::string where, where_why;
    /// The member that holds the value now read: an object's key, or for an array's element the array's key.
    const std::string* member() const {
        if (path.empty()) return nullptr;
        if (path.back().object) return &path.back().key;
        return path.size() >= 2 && path[path.size() - 2].object ? &path[path.size() - 2].key : nullptr;
    }
    std::string path_text() const {
        std::string s = "gltf";
        for (const Level& l : path) s += l.object ? "." + l.key : "[" + std::to_string(l.index) + "]";
        return s;
    }
    /// A scalar read (counted, and the array it lies in moved on): `index` whether it is a whole number from 0 to 2^31 - 1, `size` from 0 to 2^64 - 1, `number` any.
    bool value(bool index, bool size, bool number, const std::string& text) {
        const std::string* m = member();
        if (m && path.size() < free_from) {
            if (!index && is_index_member(*m)) misfit(text + " is no index (glTF's indices are whole numbers from 0 to 2147483647)");
            else if (!size && is_size_member(*m)) misfit(text + " is no size (glTF's offsets, lengths, strides and counts are whole numbers from 0)");
            else if (!number && is_number_array_member(*m)) misfit(text + " is no number");
        }
        return next();
    }
    /// Notes the first member that holds a value of the wrong kind (reported once the file is known to be a glTF).
    void misfit(const std::string& why) {
        if (where.empty()) where = path_text(), where_why = why;
    }
    bool next() {
        if (!path.empty() && !path.back().object) ++path.back().index;
        return shape.value();
    }
    bool open(bool object) {
        if (!shape.open(object)) return false;
        path.push_back({object, std::string()});
        return true;
    }
    bool close() {
        shape.close();
        path.pop_back();
        if (path.size() < free_from) free_from = SIZE_MAX;
        if (!path.empty() && !path.back().object) ++path.back().index;
        return true;
    }
    bool null() override { return value(false, false, false, "null"); }
    bool boolean(bool b) override { return value(false, false, false, b ? "true" : "false"); }
    bool number_integer(number_integer_t v) override { return value(v >= 0 && v <= 2147483647LL, v >= 0, true, std::to_string(v)); }
    bool number_unsigned(number_unsigned_t v) override { return value(v <= 2147483647ULL, true, true, std::to_string(v)); }
    bool number_float(number_float_t, const string_t& t) override { return value(false, false, true, t); }
    bool string(string_t&) override { return value(false, false, false, "a string"); }
    bool binary(binary_t&) override { return next(); }
    bool start_object(std::size_t) override {
        const std::string* m = member();
        if (m && path.size() < free_from &&
            (is_size_member(*m) || is_number_array_member(*m) || (is_index_member(*m) && *m != "indices" && *m != "nodes")))
            misfit(std::string("an object is no ") + (is_size_member(*m) ? "size" : is_index_member(*m) ? "index" : "array of numbers"));
        return open(true);
    }
    bool key(string_t& k) override {
        path.back().key = k;
        if (path.size() == free_from) free_from = SIZE_MAX;  // (a member beside extras)
        if (free_from == SIZE_MAX && (k == "extras" || k == "extensions")) free_from = path.size();
        return true;
    }
    bool end_object() override { return close(); }
    bool start_array(std::size_t) override {
        const std::string* m = member();
        if (m && path.size() < free_from && ((is_index_member(*m) && *m != "children" && *m != "nodes" && *m != "joints") || is_size_member(*m)))
            misfit(std::string("an array is no ") + (is_size_member(*m) ? "size" : "index"));
        if (m && path.size() < free_from && is_number_array_member(*m) && !path.back().object) misfit("an array is no number");
        return open(false);
    }
    bool end_array() override { return close(); }
    bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }  // (tinygltf says why)
};

/// Refuses a glTF whose JSON (a .gltf's text, a GLB's first chunk) passes a limit of Gltf_json_check; returns the first
/// member that holds a value of the wrong kind, as the field and why (empty where there is none), and the JSON text.
struct Json_check {
    std::string where, why;
    std::string_view text;
};
Json_check check_json_size(const std::string& bytes, bool glb) {
    std::string_view text(bytes);
    if (glb) {
        if (bytes.size() < 20 || bytes.compare(16, 4, "JSON") != 0) return {};  // (tinygltf refuses it)
        const auto u = [&](std::size_t at) { return static_cast<std::size_t>(static_cast<unsigned char>(bytes[at])); };
        const std::size_t len = u(12) | u(13) << 8 | u(14) << 16 | u(15) << 24;
        if (len > bytes.size() - 20) return {};
        text = text.substr(20, len);
    }
    Gltf_json_check c;
    nlohmann::json::sax_parse(text.begin(), text.end(), &c, nlohmann::json::input_format_t::json, false);
    if (!c.shape.why().empty())
        throw Input_error(glb ? "glb" : "gltf",
                          "its JSON " + c.shape.why() + ": more than a camera's scene needs; export the camera's part of the scene");
    return {c.where, c.where_why, text};
}

/// Extensions that change no node, camera, animation or accessor that a track is measured from (meshes, materials,
/// textures, lights): a file that requires one of them is read.  Any other required extension is refused: glTF 2.0
/// (3.12) says a loader must not load a file whose required extensions it does not support, and measuring one
/// measured another track (the seventeenth red team's T10: EXT_meshopt_compression measured the fallback bytes).
bool extension_is_harmless(const std::string& e) {
    static const char* const names[] = {"KHR_draco_mesh_compression", "KHR_mesh_quantization", "KHR_texture_transform",
                                        "KHR_texture_basisu",         "EXT_texture_webp",      "EXT_texture_avif",
                                        "KHR_lights_punctual",        "KHR_animation_pointer"};  // (its node channels are refused below)
    return e.rfind("KHR_materials_", 0) == 0 || std::any_of(std::begin(names), std::end(names), [&](const char* n) { return e == n; });
}

/// The number of elements of the glTF's top-level array `c` (0 where it has none).
std::size_t collection_size(const nlohmann::json& g, const char* c) {
    const auto it = g.find(c);
    return it != g.end() && it->is_array() ? it->size() : 0;
}

/// A KHR_animation_pointer channel's pointer (a channel without a target node): a JSON pointer (RFC 6901) into a
/// material, mesh, texture, camera's lens or an extension's object moves no node and is not read; a node's, or one
/// that names nothing in the file, is refused.
void check_animation_pointer(const nlohmann::json& g, const std::string& ptr, const std::string& field) {
    const auto count = [&](const char* c) { return collection_size(g, c); };
    // a JSON pointer (RFC 6901) into a material, mesh, texture, camera's lens or an extension's object: it moves no
    // node and is not read; a node's, or one that names nothing in the file, is refused (the eighteenth red team's
    // G3: "nodes/0/rotation", "/Nodes/0/rotation", "" were not read and not refused)
    // (64 million slashes made 64 million segments, 3.26 GB: the nineteenth red team's G5)
    if (ptr.size() > 1024) throw Input_error(field, "a JSON pointer of more than 1024 characters names nothing a glTF holds");
    const std::string shown = "\"" + utf8_prefix(ptr, 60) + "\"";
    std::vector<std::string> seg;
    for (std::size_t at = 0; at < ptr.size() && ptr[at] == '/';) {
        const std::size_t next = ptr.find('/', at + 1);
        std::string x = ptr.substr(at + 1, next == std::string::npos ? std::string::npos : next - at - 1), d;
        for (std::size_t k = 0; k < x.size(); ++k)  // (~1 is /, ~0 is ~)
            d += x[k] == '~' && k + 1 < x.size() && (x[k + 1] == '0' || x[k + 1] == '1') ? (x[++k] == '0' ? '~' : '/') : x[k];
        seg.push_back(d);
        if (next == std::string::npos) break;
        at = next;
    }
    const bool pointer_form = !ptr.empty() && ptr[0] == '/' && seg.size() >= 2;
    const bool collection = pointer_form && (seg[0] == "materials" || seg[0] == "meshes" || seg[0] == "textures" || seg[0] == "cameras");
    if (pointer_form && seg[0] == "nodes")
        throw Input_error(field, shown +
                                     " animates a node through KHR_animation_pointer, which rmdf does not read: export the animation as node "
                                     "channels (target.node and path)");
    const auto whole = [](const std::string& x) {
        return !x.empty() && x.size() < 10 && x.find_first_not_of("0123456789") == std::string::npos && (x.size() == 1 || x[0] != '0');
    };
    const bool extension = pointer_form && seg[0] == "extensions" && g.contains("extensions") && g["extensions"].is_object() &&
                           g["extensions"].contains(seg[1]);  // (the extension named: the nineteenth red team's G6)
    if (!(collection ? whole(seg[1]) && std::stoul(seg[1]) < count(seg[0].c_str()) : extension))
        throw Input_error(field, shown +
                                     " names no material, mesh, texture, camera or extension of this file (a JSON pointer such as "
                                     "/materials/0/emissiveFactor): rmdf reads node channels only");
}

/// Every index the glTF 2.0 schema defines (outside extras and extensions) names something the file holds, read
/// from the file's own JSON: tinygltf drops a channel without a target node or a sampler without a word, and
/// reports a bad image view in its own words; a channel's target node 5 of a file of one node was dropped and
/// reported as "no animation moves the camera" (the sixteenth red team's T5e), a KHR_animation_pointer channel
/// on the camera's rotation dropped and another track measured (the seventeenth's T10).  Values of the wrong kind
/// are the pre-pass's (Gltf_json_check); this names the first index out of range, in the file's order of collections.
void check_members(const nlohmann::json& g) {
    if (!g.is_object()) return;
    using nlohmann::json;
    const auto count = [&](const char* c) { return collection_size(g, c); };
    const auto index = [](const json& o, const char* key, const std::string& where, std::size_t n, const char* what) {
        if (!o.is_object()) return;
        const auto it = o.find(key);
        if (it == o.end() || !it->is_number_integer()) return;  // (absent; or the pre-pass's misfit)
        const long long i = it->get<long long>();
        if (i < 0 || static_cast<unsigned long long>(i) >= n)
            throw Input_error(where + "." + key, std::to_string(i) + " names no " + what + " (the file holds " + std::to_string(n) + ")");
    };
    const auto each = [](const json& o, const char* key, const std::string& where, auto&& f) {
        if (!o.is_object()) return;
        const auto it = o.find(key);
        if (it == o.end() || !it->is_array()) return;
        for (std::size_t k = 0; k < it->size(); ++k) f((*it)[k], where + "." + key + "[" + std::to_string(k) + "]");
    };
    // an array of indices (scene nodes, children, joints)
    const auto indices = [&](const json& o, const char* key, const std::string& where, std::size_t n, const char* what) {
        each(o, key, where, [&](const json& v, const std::string& w) {
            if (v.is_number_integer() && (v.get<long long>() < 0 || static_cast<unsigned long long>(v.get<long long>()) >= n))
                throw Input_error(w, std::to_string(v.get<long long>()) + " names no " + what + " (the file holds " + std::to_string(n) + ")");
        });
    };
    const std::size_t nodes = count("nodes"), accessors = count("accessors"), views = count("bufferViews");
    if (g.contains("extensionsRequired") &&
        !g["extensionsRequired"].is_array())  // (a string was read as no requirement: the eighteenth red team's G2)
        throw Input_error("gltf.extensionsRequired", "is no array of extension names (glTF 2.0: an array of strings)");
    if (g.contains("extensionsUsed") && !g["extensionsUsed"].is_array())
        throw Input_error("gltf.extensionsUsed", "is no array of extension names (glTF 2.0: an array of strings)");
    each(g, "extensionsRequired", "gltf", [&](const json& e, const std::string& w) {
        if (!e.is_string()) throw Input_error(w, "is no extension name (glTF 2.0: a string)");
        if (!extension_is_harmless(e.get<std::string>()))
            throw Input_error(w, "\"" + utf8_prefix(e.get<std::string>(), 60) +
                                     "\" is required by the file and not read by rmdf (glTF 2.0, 3.12: a loader must then refuse the file); "
                                     "export the camera without it");
    });
    index(g, "scene", "gltf", count("scenes"), "scene");
    each(g, "scenes", "gltf", [&](const json& sc, const std::string& w) { indices(sc, "nodes", w, nodes, "node"); });
    each(g, "nodes", "gltf", [&](const json& n, const std::string& w) {
        index(n, "camera", w, count("cameras"), "camera");
        indices(n, "children", w, nodes, "node");
        index(n, "mesh", w, count("meshes"), "mesh");
        index(n, "skin", w, count("skins"), "skin");
    });
    each(g, "skins", "gltf", [&](const json& s, const std::string& w) {
        indices(s, "joints", w, nodes, "node");
        index(s, "skeleton", w, nodes, "node");
        index(s, "inverseBindMatrices", w, accessors, "accessor");
    });
    each(g, "meshes", "gltf", [&](const json& m, const std::string& w) {
        each(m, "primitives", w, [&](const json& p, const std::string& wp) {
            const auto attributes = [&](const json& a, const std::string& wa) {
                if (a.is_object())
                    for (auto it = a.begin(); it != a.end(); ++it) index(a, it.key().c_str(), wa, accessors, "accessor");
            };
            if (p.is_object() && p.contains("attributes")) attributes(p["attributes"], wp + ".attributes");
            index(p, "indices", wp, accessors, "accessor");
            index(p, "material", wp, count("materials"), "material");
            each(p, "targets", wp, attributes);
        });
    });
    each(g, "materials", "gltf", [&](const json& m, const std::string& w) {
        const std::size_t textures = count("textures");
        for (const char* t : {"normalTexture", "occlusionTexture", "emissiveTexture"})
            if (m.is_object() && m.contains(t)) index(m[t], "index", w + "." + t, textures, "texture");
        if (m.is_object() && m.contains("pbrMetallicRoughness") && m["pbrMetallicRoughness"].is_object())
            for (const char* t : {"baseColorTexture", "metallicRoughnessTexture"})
                if (m["pbrMetallicRoughness"].contains(t))
                    index(m["pbrMetallicRoughness"][t], "index", w + ".pbrMetallicRoughness." + t, textures, "texture");
    });
    each(g, "textures", "gltf", [&](const json& t, const std::string& w) {
        index(t, "sampler", w, count("samplers"), "texture sampler");
        index(t, "source", w, count("images"), "image");
    });
    each(g, "images", "gltf", [&](const json& im, const std::string& w) { index(im, "bufferView", w, views, "buffer view"); });
    each(g, "accessors", "gltf", [&](const json& a, const std::string& w) {
        index(a, "bufferView", w, views, "buffer view");
        if (a.is_object() && a.contains("sparse") && a["sparse"].is_object())
            for (const char* part : {"indices", "values"})
                if (a["sparse"].contains(part)) index(a["sparse"][part], "bufferView", w + ".sparse." + part, views, "buffer view");
    });
    each(g, "bufferViews", "gltf", [&](const json& v, const std::string& w) { index(v, "buffer", w, count("buffers"), "buffer"); });
    each(g, "animations", "gltf", [&](const json& an, const std::string& w) {
        const std::size_t samplers = an.is_object() && an.contains("samplers") && an["samplers"].is_array() ? an["samplers"].size() : 0;
        each(an, "channels", w, [&](const json& ch, const std::string& wc) {
            if (!ch.is_object() || !ch.contains("sampler")) throw Input_error(wc + ".sampler", "is missing (glTF 2.0: every channel has one)");
            index(ch, "sampler", wc, samplers, "sampler of its animation");
            if (!ch.contains("target") || !ch["target"].is_object())
                throw Input_error(wc + ".target", "is missing (glTF 2.0: every channel has one)");
            const json& t = ch["target"];
            if (t.contains("node")) {
                index(t, "node", wc + ".target", nodes, "node");
                return;
            }
            // no node: the target is an extension's; KHR_animation_pointer's "/nodes/..." moves a node rmdf would not see
            const json* pointer = nullptr;
            if (t.contains("extensions") && t["extensions"].is_object() && t["extensions"].contains("KHR_animation_pointer") &&
                t["extensions"]["KHR_animation_pointer"].is_object() && t["extensions"]["KHR_animation_pointer"].contains("pointer"))
                pointer = &t["extensions"]["KHR_animation_pointer"]["pointer"];
            if (!pointer || !pointer->is_string())
                throw Input_error(wc + ".target.node", "is missing, and no KHR_animation_pointer names what the channel moves");
            check_animation_pointer(g, pointer->get<std::string>(), wc + ".target.extensions.KHR_animation_pointer.pointer");
        });
        each(an, "samplers", w, [&](const json& s, const std::string& ws) {
            for (const char* k : {"input", "output"}) {
                if (!s.is_object() || !s.contains(k)) throw Input_error(ws + "." + k, "is missing (glTF 2.0: every sampler has one)");
                index(s, k, ws, accessors, "accessor");
            }
        });
    });
}

/// What the model tinygltf read must hold beyond its indices (check_members): unique children, channel paths the
/// glTF defines.
void check_model(const tinygltf::Model& m) {
    // the hierarchy is a set of disjoint strict trees and a scene lists roots, each once (glTF 2.0, 3.5.3): a cycle,
    // a second parent or a scene root that is a child elsewhere was accepted away from the camera (the eighteenth
    // red team's G4); the camera's own chain is checked again where it is walked
    std::vector<int> parent(m.nodes.size(), -1);
    for (std::size_t k = 0; k < m.nodes.size(); ++k)
        for (const int c : m.nodes[k].children) {
            const std::size_t ci = static_cast<std::size_t>(c);  // (in range: check_members)
            if (parent[ci] == static_cast<int>(k))
                throw Input_error("gltf.nodes[" + std::to_string(k) + "].children",
                                  "lists node " + std::to_string(c) + " twice (glTF 2.0: children are unique)");
            if (parent[ci] >= 0)
                throw Input_error("gltf.nodes[" + std::to_string(c) + "]", "is a child of nodes " + std::to_string(parent[ci]) + " and " +
                                                                               std::to_string(k) +
                                                                               ": a glTF node has at most one parent (glTF 2.0, 3.5.3)");
            parent[ci] = static_cast<int>(k);
        }
    std::vector<char> state(m.nodes.size(), 0);  // 0 unseen, 1 on the walk, 2 reaches a root
    for (std::size_t k = 0; k < m.nodes.size(); ++k) {
        std::vector<std::size_t> walk;
        std::size_t at = k;
        while (state[at] == 0) {
            state[at] = 1;
            walk.push_back(at);
            if (parent[at] < 0) break;
            at = static_cast<std::size_t>(parent[at]);
        }
        if (state[at] == 1 && parent[at] >= 0)
            throw Input_error("gltf.nodes[" + std::to_string(at) + "]", "is its own ancestor (glTF 2.0: the node hierarchy holds no cycle)");
        for (const std::size_t w : walk) state[w] = 2;
    }
    std::vector<std::size_t> listed(m.nodes.size(), SIZE_MAX);  // (the scene that last listed the node)
    for (std::size_t k = 0; k < m.scenes.size(); ++k) {
        const std::vector<int>& roots = m.scenes[k].nodes;
        for (std::size_t j = 0; j < roots.size(); ++j) {
            const std::string where = "gltf.scenes[" + std::to_string(k) + "].nodes[" + std::to_string(j) + "]";
            if (parent[static_cast<std::size_t>(roots[j])] >= 0)
                throw Input_error(where, "node " + std::to_string(roots[j]) + " is a child of node " +
                                             std::to_string(parent[static_cast<std::size_t>(roots[j])]) + " (glTF 2.0: a scene lists root nodes)");
            if (std::exchange(listed[static_cast<std::size_t>(roots[j])], k) == k)
                throw Input_error(where, "lists node " + std::to_string(roots[j]) + " twice (glTF 2.0: a scene's nodes are unique)");
        }
    }
    for (std::size_t a = 0; a < m.animations.size(); ++a)
        for (std::size_t c = 0; c < m.animations[a].channels.size(); ++c) {
            const std::string& path = m.animations[a].channels[c].target_path;
            if (path != "translation" && path != "rotation" && path != "scale" && path != "weights")
                throw Input_error("gltf.animations[" + std::to_string(a) + "].channels[" + std::to_string(c) + "].target.path",
                                  "\"" + utf8_prefix(path, 40) + "\" is no glTF animation path (translation, rotation, scale or weights)");
        }
}

tinygltf::Model load(const std::string& bytes, const std::string& base_dir) {
    tinygltf::TinyGLTF loader;
    std::string dir = base_dir;
    if (!dir.empty() && dir.back() != '/') dir += '/';
    loader.SetFsCallbacks({&file_exists, &expand_path, &read_whole_file, &write_nothing, &dir});
    loader.SetImageLoader(&skip_image, nullptr);
    tinygltf::Model m;
    std::string err, warn;
    if (bytes.size() > 0xffffffffu) throw Input_error("gltf", "file larger than 4 GiB");
    const bool glb = bytes.size() >= 4 && bytes.compare(0, 4, "glTF") == 0;
    const Json_check pre = check_json_size(bytes, glb);
    // (after the kinds of values, before tinygltf's words: what is wrong is named by its path in the file)
    const auto members = [&] {
        if (!pre.where.empty()) throw Input_error(pre.where, pre.why);
        const nlohmann::json j = nlohmann::json::parse(pre.text.begin(), pre.text.end(), nullptr, false);
        if (!j.is_discarded()) check_members(j);
    };
    const bool ok = glb ? loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                                      static_cast<unsigned>(bytes.size()), dir)
                        : loader.LoadASCIIFromString(&m, &err, &warn, bytes.data(), static_cast<unsigned>(bytes.size()), dir);
    if (!ok) {
        // in the project's words: what the file is, when it is not a glTF at all
        if (!glb) {
            nlohmann::json j;
            try {
                j = parse_json_keeping_numbers(bytes);
            } catch (const Input_error& e) {  // ("not valid JSON at line L, column C: ...")
                throw Input_error("gltf", "not a glTF 2.0 file (nor a GLB): " + std::string(e.what()).substr(e.field.size() + 2));
            }
            if (!j.is_object() || !j.contains("asset"))
                throw Input_error("gltf",
                                  "not a glTF 2.0 file: JSON without the \"asset\" object that every glTF holds (expected a .gltf or a .glb)");
        }
        members();
        throw Input_error(glb ? "glb" : "gltf", "not a readable glTF 2.0 file: " + one_line(err.empty() ? "tinygltf refused it" : err));
    }
    members();
    check_model(m);
    return m;
}

/// The floats of an accessor (componentType FLOAT; glTF animation data), `components` per element.
std::vector<double> floats(const tinygltf::Model& m, int index, int components, const std::string& where) {
    if (index < 0 || static_cast<std::size_t>(index) >= m.accessors.size()) throw Input_error(where, "accessor index out of range");
    const tinygltf::Accessor& a = m.accessors[static_cast<std::size_t>(index)];
    const std::string f = "gltf.accessors[" + std::to_string(index) + "]";
    if (a.sparse.isSparse)  // (measuring the dense data alone measured another track: the sixteenth red team's T9)
        throw Input_error(f + ".sparse", "sparse accessors are not read (glTF 2.0, 3.6.2.3): export the animation with its data in full");
    if (a.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT) throw Input_error(f, "animation data must be float (componentType 5126)");
    if (tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type)) != components)
        throw Input_error(f, "expected " + std::to_string(components) + " components per element");
    if (a.bufferView < 0 || static_cast<std::size_t>(a.bufferView) >= m.bufferViews.size()) throw Input_error(f, "has no buffer view");
    const tinygltf::BufferView& bv = m.bufferViews[static_cast<std::size_t>(a.bufferView)];
    if (bv.buffer < 0 || static_cast<std::size_t>(bv.buffer) >= m.buffers.size()) throw Input_error(f, "buffer index out of range");
    const std::vector<unsigned char>& b = m.buffers[static_cast<std::size_t>(bv.buffer)].data;
    const std::string fv = "gltf.bufferViews[" + std::to_string(a.bufferView) + "]";
    // every sum and product below is checked before it is formed: the offsets, lengths and counts are the file's
    // 64-bit numbers, and a sum that wraps round 2^64 would pass a plain bounds check
    if (bv.byteOffset > b.size() || bv.byteLength > b.size() - bv.byteOffset) throw Input_error(fv, "runs past its buffer");
    const std::size_t element = 4u * static_cast<std::size_t>(components);
    const std::size_t stride = bv.byteStride ? bv.byteStride : element;
    if (stride < element)
        throw Input_error(fv + ".byteStride", std::to_string(stride) + " is less than the " + std::to_string(element) + "-byte element of " + f);
    if (a.count == 0) throw Input_error(f, "is empty");
    // the accessor's elements inside the view: byteOffset + stride * (count - 1) + element <= byteLength
    if (a.byteOffset > bv.byteLength || element > bv.byteLength - a.byteOffset || a.count - 1 > (bv.byteLength - a.byteOffset - element) / stride)
        throw Input_error(f, "runs past its buffer view (byteOffset " + std::to_string(a.byteOffset) + ", count " + std::to_string(a.count) +
                                 ", stride " + std::to_string(stride) + ", view length " + std::to_string(bv.byteLength) + ")");
    const std::size_t off = bv.byteOffset + a.byteOffset;  // <= b.size(): checked above
    std::vector<double> out;
    out.reserve(a.count * static_cast<std::size_t>(components));  // count <= byteLength / 4: bounded by the buffer
    for (std::size_t k = 0; k < a.count; ++k)
        for (int c = 0; c < components; ++c) {
            float x;
            std::memcpy(&x, b.data() + off + stride * k + 4u * static_cast<std::size_t>(c), 4);
            if (!std::isfinite(x)) throw Input_error(f, "holds a value that is not finite");
            out.push_back(x);
        }
    return out;
}

/// One animated property (translation, rotation or scale) of one node.
struct Channel {
    std::string interpolation;  ///< LINEAR, STEP or CUBICSPLINE
    std::vector<double> t, y;   ///< times; values (CUBICSPLINE: in-tangent, value, out-tangent per key)
    int n = 3;                  ///< components
    std::string where;

    std::vector<double> at(double x) const {
        const std::size_t K = t.size();
        const int stride = interpolation == "CUBICSPLINE" ? 3 : 1;
        auto value = [&](std::size_t k, int part) {  // part: 0 in-tangent, 1 value, 2 out-tangent
            std::vector<double> v(static_cast<std::size_t>(n));
            const std::size_t base =
                (k * static_cast<std::size_t>(stride) + static_cast<std::size_t>(stride == 3 ? part : 0)) * static_cast<std::size_t>(n);
            for (int c = 0; c < n; ++c) v[static_cast<std::size_t>(c)] = y[base + static_cast<std::size_t>(c)];
            return v;
        };
        if (x <= t.front()) return value(0, 1);
        if (x >= t.back()) return value(K - 1, 1);
        const std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), x) - t.begin()) - 1;
        const double h = t[k + 1] - t[k], s = (x - t[k]) / h;
        std::vector<double> out(static_cast<std::size_t>(n));
        if (interpolation == "STEP") return value(k, 1);
        const std::vector<double> a = value(k, 1), b = value(k + 1, 1);
        if (interpolation == "CUBICSPLINE") {  // glTF 2.0, Appendix C: Hermite with tangents scaled by the key interval
            const std::vector<double> ma = value(k, 2), mb = value(k + 1, 0);
            const double s2 = s * s, s3 = s2 * s;
            for (std::size_t c = 0; c < out.size(); ++c)
                out[c] = (2 * s3 - 3 * s2 + 1) * a[c] + (s3 - 2 * s2 + s) * h * ma[c] + (-2 * s3 + 3 * s2) * b[c] + (s3 - s2) * h * mb[c];
        } else if (n == 4) {  // LINEAR rotation: slerp
            double d = 0;
            for (int c = 0; c < 4; ++c) d += a[static_cast<std::size_t>(c)] * b[static_cast<std::size_t>(c)];
            std::vector<double> bb = b;
            if (d < 0) {
                d = -d;
                for (double& v : bb) v = -v;
            }
            double wa = 1 - s, wb = s;
            if (d < 0.9999995) {
                const double th = std::acos(std::min(1.0, d));
                wa = std::sin((1 - s) * th) / std::sin(th);
                wb = std::sin(s * th) / std::sin(th);
            }
            for (std::size_t c = 0; c < 4; ++c) out[c] = wa * a[c] + wb * bb[c];
        } else {
            for (std::size_t c = 0; c < out.size(); ++c) out[c] = (1 - s) * a[c] + s * b[c];
        }
        return out;
    }
};

/// The camera node: named `camera` (the node's or its camera's name), or the only one.
int camera_node(const tinygltf::Model& m, const std::string& camera) {
    std::vector<int> found;
    std::string names;
    for (std::size_t k = 0; k < m.nodes.size(); ++k) {
        const tinygltf::Node& n = m.nodes[k];
        if (n.camera < 0) continue;
        const std::string cam = static_cast<std::size_t>(n.camera) < m.cameras.size() ? m.cameras[static_cast<std::size_t>(n.camera)].name : "";
        names += (names.empty() ? "" : ", ") + (n.name.empty() ? "node " + std::to_string(k) : "'" + n.name + "'");
        if (camera.empty() || n.name == camera || cam == camera) found.push_back(static_cast<int>(k));
    }
    if (names.empty()) throw Input_error("gltf.nodes", "no node carries a camera");
    if (found.empty()) throw Input_error("camera", "no camera named '" + camera + "' (cameras: " + names + ")");
    if (found.size() > 1)
        throw Input_error("camera", camera.empty() ? "the file holds several cameras (" + names + "): choose one with --camera NAME"
                                                   : "several cameras are named '" + camera + "'");
    return found[0];
}

/// Column-major 4x4 matrices, as glTF.
using M4 = std::array<double, 16>;
M4 mul(const M4& a, const M4& b) {
    M4 c{};
    for (int i = 0; i < 4; ++i)
        for (int j = 0; j < 4; ++j) {
            double s = 0;
            for (int k = 0; k < 4; ++k) s += a[static_cast<std::size_t>(k * 4 + i)] * b[static_cast<std::size_t>(j * 4 + k)];
            c[static_cast<std::size_t>(j * 4 + i)] = s;
        }
    return c;
}
/// Each node's parent (-1 for a root).
std::vector<int> parents_of(const tinygltf::Model& m) {
    std::vector<int> parent(m.nodes.size(), -1);
    for (std::size_t k = 0; k < m.nodes.size(); ++k)
        for (int c : m.nodes[k].children)
            if (c >= 0 && static_cast<std::size_t>(c) < m.nodes.size()) {
                // (glTF 2.0, 3.5.3: the node hierarchy is a set of disjoint trees; a node of two parents was measured
                // through whichever came last, the fourteenth red team's T1)
                int& p = parent[static_cast<std::size_t>(c)];
                if (p >= 0 && p != static_cast<int>(k))
                    throw Input_error("gltf.nodes[" + std::to_string(c) + "]", "is a child of nodes " + std::to_string(p) + " and " +
                                                                                   std::to_string(k) +
                                                                                   ": a glTF node has at most one parent (glTF 2.0, 3.5.3)");
                p = static_cast<int>(k);
            }
    return parent;
}

/// A node's matrix, translation, rotation and scale: absent, or of glTF's 16, 3, 4, 3 finite numbers
/// (tinygltf keeps these arrays at whatever length the file gives; [1] was read past its end).
void check_node_arrays(const tinygltf::Node& node, int n) {
    const std::string where = "gltf.nodes[" + std::to_string(n) + "]";
    for (const auto& [name, a, len] : {std::tuple<const char*, const std::vector<double>*, std::size_t>{"matrix", &node.matrix, 16},
                                       {"translation", &node.translation, 3},
                                       {"rotation", &node.rotation, 4},
                                       {"scale", &node.scale, 3}}) {
        if (!a->empty() && a->size() != len)
            throw Input_error(where + "." + name, "expected " + std::to_string(len) + " numbers, found " + std::to_string(a->size()));
        for (const double x : *a)
            if (!std::isfinite(x)) throw Input_error(where + "." + name, "holds a number that is not finite");
    }
}

M4 trs(const std::vector<double>& t, const std::vector<double>& r, const std::vector<double>& s) {
    const double x = r[0], y = r[1], z = r[2], w = r[3];
    const double R[9] = {1 - 2 * (y * y + z * z), 2 * (x * y + z * w),     2 * (x * z - y * w),       // column 0
                         2 * (x * y - z * w),     1 - 2 * (x * x + z * z), 2 * (y * z + x * w),       // column 1
                         2 * (x * z + y * w),     2 * (y * z - x * w),     1 - 2 * (x * x + y * y)};  // column 2
    M4 m{};
    for (int c = 0; c < 3; ++c)
        for (int rr = 0; rr < 3; ++rr) m[static_cast<std::size_t>(c * 4 + rr)] = R[c * 3 + rr] * s[static_cast<std::size_t>(c)];
    m[12] = t[0];
    m[13] = t[1];
    m[14] = t[2];
    m[15] = 1;
    return m;
}

/// The node named `name` (the target of --target-node).
int named_node(const tinygltf::Model& m, const std::string& name) {
    std::string names;
    int found = -1, shown = 0;
    std::size_t unnamed = 0;
    for (std::size_t k = 0; k < m.nodes.size(); ++k) {
        if (m.nodes[k].name == name) {
            if (found >= 0) throw Input_error("target_node", "several nodes are named '" + name + "'");
            found = static_cast<int>(k);
        }
        if (m.nodes[k].name.empty()) ++unnamed;  // (listed as '' they read as a name: the sixteenth red team's C5)
        else if (shown++ < 20) names += (names.empty() ? "" : ", ") + ("'" + utf8_prefix(m.nodes[k].name, 60) + "'");
    }
    if (found < 0) {
        std::string have = names.empty()
                               ? "the file names none of its " + std::to_string(m.nodes.size()) + " nodes"
                               : "nodes: " + names + (shown > 20 ? ", ..." : "") + (unnamed ? " and " + std::to_string(unnamed) + " unnamed" : "");
        throw Input_error("target_node", "no node named '" + name + "' (" + have + ")");
    }
    return found;
}

/// A node of a chain, taken once: its channels, or its fixed local transform (a node no channel moves).
struct Link {
    int n;
    const Channel *r = nullptr, *t = nullptr, *sc = nullptr;
    M4 fixed{};
};
using Channels = std::map<std::pair<int, std::string>, Channel>;

std::vector<Link> links_of(const tinygltf::Model& m, const Channels& channels, const std::vector<int>& nodes) {
    std::vector<Link> out;
    for (int n : nodes) {
        const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(n)];
        check_node_arrays(node, n);
        Link l{n};
        auto find = [&](const char* path) -> const Channel* {
            const auto it = channels.find({n, path});
            return it == channels.end() ? nullptr : &it->second;
        };
        l.r = find("rotation"), l.t = find("translation"), l.sc = find("scale");
        const bool animated = l.r || l.t || l.sc;
        if (node.matrix.size() == 16) {
            if (animated) throw Input_error("gltf.nodes[" + std::to_string(n) + "]", "an animated node must not have a matrix (glTF 2.0, 5.25)");
            std::copy(node.matrix.begin(), node.matrix.end(), l.fixed.begin());
        } else if (!animated) {
            std::vector<double> r = node.rotation.empty() ? std::vector<double>{0, 0, 0, 1} : node.rotation;
            const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
            if (!(rn > 1e-6)) throw Input_error("gltf.nodes[" + std::to_string(n) + "].rotation", "is not a rotation (zero quaternion)");
            for (double& x : r) x /= rn;
            l.fixed = trs(node.translation.empty() ? std::vector<double>{0, 0, 0} : node.translation, r,
                          node.scale.empty() ? std::vector<double>{1, 1, 1} : node.scale);
        }
        out.push_back(l);
    }
    return out;
}

/// The world transform at t of the chain's last node (root first).
M4 world_of(const tinygltf::Model& m, const std::vector<Link>& ls, double t) {
    M4 world{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    for (const Link& l : ls) {
        if (!(l.r || l.t || l.sc)) {
            world = mul(world, l.fixed);
            continue;
        }
        const tinygltf::Node& node = m.nodes[static_cast<std::size_t>(l.n)];
        auto get = [&](const Channel* c, const std::vector<double>& still, std::vector<double> dflt) {
            if (c) return c->at(t);
            return still.empty() ? dflt : still;
        };
        std::vector<double> r = get(l.r, node.rotation, {0, 0, 0, 1});
        const double rn = std::sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
        if (!(rn > 1e-6)) throw Input_error("gltf.nodes[" + std::to_string(l.n) + "].rotation", "is not a rotation (zero quaternion)");
        for (double& x : r) x /= rn;
        world = mul(world, trs(get(l.t, node.translation, {0, 0, 0}), r, get(l.sc, node.scale, {1, 1, 1})));
    }
    return world;
}

}  // namespace

std::vector<Track_sample> read_gltf_track(const std::string& bytes, const std::string& base_dir, const std::string& camera,
                                          const std::string& target_node, std::vector<std::string>* warnings) {
    const tinygltf::Model m = load(bytes, base_dir);
    const int cam = camera_node(m, camera);
    const std::vector<int> parent = parents_of(m);
    // the chains root .. camera node and root .. target node
    auto chain_of = [&](int node) {
        std::vector<int> ch;
        for (int n = node; n >= 0; n = parent[static_cast<std::size_t>(n)]) {
            if (ch.size() > m.nodes.size()) throw Input_error("gltf.nodes", "the node hierarchy has a cycle");
            // (each sample composes the whole chain: its depth times the samples is the work)
            if (ch.size() >= max_track_depth)
                throw Input_error("gltf.nodes", "the camera or target node lies more than " + std::to_string(max_track_depth) +
                                                    " levels deep in the node hierarchy (the most audit-track composes)");
            ch.insert(ch.begin(), n);
        }
        return ch;
    };
    const std::vector<int> chain = chain_of(cam);
    const std::vector<int> tchain = target_node.empty() ? std::vector<int>() : chain_of(named_node(m, target_node));
    // the channels that move a node of the chain, from every animation
    Channels channels;
    std::map<std::pair<int, std::string>, std::string> owner;
    for (std::size_t a = 0; a < m.animations.size(); ++a) {
        const tinygltf::Animation& an = m.animations[a];
        for (std::size_t c = 0; c < an.channels.size(); ++c) {
            const tinygltf::AnimationChannel& ch = an.channels[c];
            if ((std::find(chain.begin(), chain.end(), ch.target_node) == chain.end() &&
                 std::find(tchain.begin(), tchain.end(), ch.target_node) == tchain.end()) ||
                ch.target_path == "weights")
                continue;
            const std::string where = "gltf.animations[" + std::to_string(a) + "].channels[" + std::to_string(c) + "]";
            const std::pair<int, std::string> key{ch.target_node, ch.target_path};
            if (owner.count(key))
                throw Input_error(where, "animates the " + ch.target_path + " of node " + std::to_string(ch.target_node) + " already animated by " +
                                             owner[key] + " (one animation per node and property is read)");
            if (ch.sampler < 0 || static_cast<std::size_t>(ch.sampler) >= an.samplers.size()) throw Input_error(where, "sampler index out of range");
            const tinygltf::AnimationSampler& smp = an.samplers[static_cast<std::size_t>(ch.sampler)];
            Channel k;
            k.where = where;
            k.interpolation = smp.interpolation;
            k.n = ch.target_path == "rotation" ? 4 : 3;
            if (k.interpolation != "LINEAR" && k.interpolation != "STEP" && k.interpolation != "CUBICSPLINE")
                throw Input_error(where, "interpolation '" + k.interpolation + "' (LINEAR, STEP and CUBICSPLINE are read)");
            k.t = floats(m, smp.input, 1, where + ".input");
            k.y = floats(m, smp.output, k.n, where + ".output");
            const std::size_t per = k.interpolation == "CUBICSPLINE" ? 3 : 1;
            if (k.y.size() != per * static_cast<std::size_t>(k.n) * k.t.size())
                throw Input_error(where, k.interpolation == "CUBICSPLINE"
                                             ? "a CUBICSPLINE sampler needs three outputs (in-tangent, value, out-tangent) per input time"
                                             : "its sampler has " + std::to_string(k.y.size() / static_cast<std::size_t>(k.n)) + " outputs for " +
                                                   std::to_string(k.t.size()) + " input times");
            for (std::size_t j = 1; j < k.t.size(); ++j)
                if (!(k.t[j] > k.t[j - 1])) throw Input_error(where + ".input", "times must increase");
            // CUBICSPLINE quaternions are interpolated componentwise (glTF 2.0, Appendix C): neighbouring keys of
            // opposite signs swing the long way round between them, as the file is played
            if (warnings && k.interpolation == "CUBICSPLINE" && k.n == 4) {
                std::size_t flips = 0, first = 0;
                for (std::size_t j = 1; j < k.t.size(); ++j) {
                    double d = 0;
                    for (std::size_t c = 0; c < 4; ++c) d += k.y[(3 * (j - 1) + 1) * 4 + c] * k.y[(3 * j + 1) * 4 + c];
                    if (d < 0 && flips++ == 0) first = j;
                }
                if (flips > 0)
                    warnings->push_back(where + ": " + std::to_string(flips) +
                                        " pair(s) of neighbouring CUBICSPLINE rotation keys have opposite signs "
                                        "(first: keys " +
                                        std::to_string(first - 1) + " and " + std::to_string(first) +
                                        "): the rotation swings the long way round there as the file is played, and is measured so");
            }
            owner[key] = "gltf.animations[" + std::to_string(a) + "] ('" + an.name + "')";
            channels[key] = std::move(k);
        }
    }
    if (channels.empty()) throw Input_error("gltf.animations", "no animation moves the camera node or its parents");
    // sample times: every key time; CUBICSPLINE keys are subdivided (the motion between them is curved)
    std::vector<double> times;
    std::size_t planned = 0;  // (the samples before the merge of equal times: refused before any is evaluated)
    for (const auto& [key, ch] : channels) planned += ch.interpolation == "CUBICSPLINE" && !ch.t.empty() ? 16 * ch.t.size() - 15 : ch.t.size();
    if (planned > 4 * max_track_samples)
        throw Input_error("gltf.animations", "the channels hold " + std::to_string(planned) + " sample times (CUBICSPLINE keys count 16): at most " +
                                                 std::to_string(max_track_samples) + " samples are audited");
    for (const auto& [key, ch] : channels)
        for (std::size_t j = 0; j < ch.t.size(); ++j) {
            times.push_back(ch.t[j]);
            if (ch.interpolation == "CUBICSPLINE" && j + 1 < ch.t.size())
                for (int q = 1; q < 16; ++q) times.push_back(ch.t[j] + (ch.t[j + 1] - ch.t[j]) * q / 16.0);
        }
    std::sort(times.begin(), times.end());
    times.erase(std::unique(times.begin(), times.end(), [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::max(1.0, std::abs(a)); }),
                times.end());
    if (times.size() > max_track_samples)
        throw Input_error("gltf.animations", "holds " + std::to_string(times.size()) + " sample times: at most " + std::to_string(max_track_samples) +
                                                 " (11.5 hours at 24 fps); audit it in parts");
    const std::vector<Link> links = links_of(m, channels, chain), tlinks = links_of(m, channels, tchain);
    // (the work: every sample composes each animated node of the chains; 1M samples through 64 animated
    // parents took 20 s, the fourteenth red team's T3)
    std::size_t animated = 0;
    for (const std::vector<Link>* ls : {&links, &tlinks})
        for (const Link& l : *ls) animated += l.r || l.t || l.sc;
    if (static_cast<double>(animated) * static_cast<double>(times.size()) > static_cast<double>(max_track_transforms))
        throw Input_error("gltf.animations", std::to_string(times.size()) + " sample times through " + std::to_string(animated) +
                                                 " animated nodes (the camera's and the target's parents) are " +
                                                 std::to_string(animated * times.size()) + " node transforms: at most " +
                                                 std::to_string(max_track_transforms) +
                                                 " (a few seconds); bake the camera's animation onto one node, or audit the track in parts");
    std::vector<Track_sample> s;
    s.reserve(times.size());
    for (double t : times) {
        const M4 world = world_of(m, links, t);
        // the camera's world orientation: the columns of the upper 3x3, scale removed
        V col[3];
        for (int c = 0; c < 3; ++c) {
            col[c] =
                V(world[static_cast<std::size_t>(c * 4)], world[static_cast<std::size_t>(c * 4 + 1)], world[static_cast<std::size_t>(c * 4 + 2)]);
            if (!std::isfinite(col[c].x) || !std::isfinite(col[c].y) || !std::isfinite(col[c].z))
                throw Input_error("gltf.nodes[" + std::to_string(cam) + "]",
                                  "the camera's world transform is not finite at t = " + std::to_string(t) + " (its scales overflow)");
            if (!(norm(col[c]) > 1e-12))
                throw Input_error("gltf.nodes[" + std::to_string(cam) + "]", "the camera's world transform is singular (a zero scale)");
            col[c] = direction_of(col[c]);  // (|col| may exceed the largest double: a scale of 1e38 composed with 1e38 ...)
        }
        if (std::abs(dot(col[0], col[1])) > 1e-4 || std::abs(dot(col[0], col[2])) > 1e-4 || std::abs(dot(col[1], col[2])) > 1e-4 ||
            dot(cross(col[0], col[1]), col[2]) < 0)
            throw Input_error("gltf.nodes[" + std::to_string(cam) + "]",
                              "the camera's world transform is not a rotation with a positive scale (shear or mirror)");
        s.push_back({t, V(world[12], world[13], world[14]), camera_rotation(col[0], col[1], col[2]), std::nullopt});
        if (!tchain.empty()) {
            const M4 tw = world_of(m, tlinks, t);
            s.back().target = V(tw[12], tw[13], tw[14]);
        }
    }
    return s;
}

namespace {

tinygltf::Model motion_model(const std::vector<Keyframe>& keys) {
    const std::size_t n = keys.size();
    std::vector<float> data;
    data.reserve(8 * n);
    std::vector<double> tmin{1e300}, tmax{-1e300}, pmin(3, 1e300), pmax(3, -1e300), qmin(4, 1e300), qmax(4, -1e300);
    auto put = [&](std::vector<double>& lo, std::vector<double>& hi, std::size_t c, double x) {
        const float f = static_cast<float>(x);
        data.push_back(f);
        lo[c] = std::min(lo[c], static_cast<double>(f));
        hi[c] = std::max(hi[c], static_cast<double>(f));
    };
    for (const Keyframe& k : keys) put(tmin, tmax, 0, k.time);
    // glTF holds times as 32-bit floats, which must increase strictly: near 1e8 s they are 8 s apart
    for (std::size_t j = 1; j < n; ++j)
        if (!(data[j] > data[j - 1]))
            throw Input_error("time", "glTF holds times as 32-bit floats: samples at " + std::to_string(keys[j - 1].time) + " and " +
                                          std::to_string(keys[j].time) + " s are the same float (give key times nearer 0, or export CSV)");
    for (const Keyframe& k : keys)
        for (std::size_t c = 0; c < 3; ++c) put(pmin, pmax, c, k.position[static_cast<int>(c)]);
    for (const Keyframe& k : keys) {  // glTF order (x, y, z, w), renormalised in float
        float q[4] = {static_cast<float>(k.rotation.x), static_cast<float>(k.rotation.y), static_cast<float>(k.rotation.z),
                      static_cast<float>(k.rotation.w)};
        const float l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
        for (std::size_t c = 0; c < 4; ++c) put(qmin, qmax, c, q[c] / l);
    }
    tinygltf::Model m;
    m.asset.version = "2.0";
    m.asset.generator = "rmdf export";
    tinygltf::Buffer b;
    b.data.resize(4 * data.size());
    std::memcpy(b.data.data(), data.data(), b.data.size());  // glTF buffers are little-endian, as is this machine
    m.buffers.push_back(b);
    const std::size_t sizes[3] = {4 * n, 12 * n, 16 * n};
    const int types[3] = {TINYGLTF_TYPE_SCALAR, TINYGLTF_TYPE_VEC3, TINYGLTF_TYPE_VEC4};
    const std::vector<double>* lo[3] = {&tmin, &pmin, &qmin};
    const std::vector<double>* hi[3] = {&tmax, &pmax, &qmax};
    std::size_t off = 0;
    for (int k = 0; k < 3; ++k) {
        tinygltf::BufferView v;
        v.buffer = 0;
        v.byteOffset = off;
        v.byteLength = sizes[k];
        off += sizes[k];
        m.bufferViews.push_back(v);
        tinygltf::Accessor a;
        a.bufferView = k;
        a.byteOffset = 0;
        a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        a.count = n;
        a.type = types[k];
        a.minValues = *lo[k];
        a.maxValues = *hi[k];
        m.accessors.push_back(a);
    }
    tinygltf::Camera c;
    c.type = "perspective";
    c.perspective.yfov = 0.8;
    c.perspective.znear = 0.01;
    // tinygltf writes zfar whatever its value (0 is invalid): far beyond the motion
    double reach = 1;
    for (const Keyframe& k : keys) reach = std::max(reach, norm(k.position));
    c.perspective.zfar = 100 * reach;
    m.cameras.push_back(c);
    tinygltf::Node node;
    node.name = "rmdf camera";
    node.camera = 0;
    m.nodes.push_back(node);
    tinygltf::Scene sc;
    sc.nodes = {0};
    m.scenes.push_back(sc);
    m.defaultScene = 0;
    tinygltf::Animation an;
    an.name = "rmdf motion";
    for (int k = 0; k < 2; ++k) {
        tinygltf::AnimationSampler smp;
        smp.input = 0;
        smp.output = k + 1;
        smp.interpolation = "LINEAR";
        an.samplers.push_back(smp);
        tinygltf::AnimationChannel ch;
        ch.sampler = k;
        ch.target_node = 0;
        ch.target_path = k == 0 ? "translation" : "rotation";
        an.channels.push_back(ch);
    }
    m.animations.push_back(an);
    return m;
}

std::string write(const std::vector<Keyframe>& keys, bool binary) {
    const tinygltf::Model m = motion_model(keys);
    tinygltf::TinyGLTF w;
    std::ostringstream out;
    if (!w.WriteGltfSceneToStream(&m, out, !binary, binary)) throw std::runtime_error("tinygltf could not write the motion");
    return out.str();
}

}  // namespace

std::string to_gltf(const std::vector<Keyframe>& keys) { return write(keys, false); }
std::string to_glb(const std::vector<Keyframe>& keys) { return write(keys, true); }

}  // namespace rmdf
