#pragma once
// The output folder of simulate, run, render, plot and analyze -o, checked before any work: created with its
// parents, and a file created and removed in it, so a folder that cannot be written costs the user no
// simulation or render (README: exit 1, a runtime failure, not bad input).
#include <string>

namespace rotorlab {

// Throws std::runtime_error "output folder 'DIR': cannot create it: REASON" or "... is not writable: REASON".
void prepare_output_folder(const std::string& dir);

}  // namespace rotorlab
