// Running a computation in a child process with a time budget: the exact stage over
// CORE::Expr (signs of deep radicals may take very long) and nothing else.
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace rmdf {

struct Child_result {
    bool ok = false;
    std::string output;       ///< what f returned (when ok)
    std::string why;          ///< why not ok: the budget ran out, the child failed, ...
    std::string diagnostics;  ///< what CORE wrote to its diagnostics file (Core_Diagnostics), if anything
    double seconds = 0;
};

/// The address space of the child (bytes): 768 MiB, so that the child and its parent together stay
/// below 1 GB.
inline constexpr std::size_t child_address_space = std::size_t(768) << 20;

/// Runs f() in a forked child with `seconds` of wall time, in a fresh temporary working
/// directory (so that a library writing files there, as CORE writes "Core_Diagnostics", leaves
/// nothing in the user's directory; the files' text is returned in `diagnostics` and the
/// directory removed; the child's stderr is one of those files), at most child_address_space of
/// address space.  f's exceptions, or its death, make the result not ok, with their message.
Child_result run_in_child(double seconds, const std::function<std::string()>& f);

}  // namespace rmdf
