#pragma once
// A test hook that makes the signal tests deterministic: ROTORLAB_SIGNAL_AT="COMMAND/STAGE:SIGNAL[:MODE]"
// makes the command COMMAND (simulate, run, batch, ...) raise SIGNAL (INT, TERM, HUP, QUIT, PIPE) the first
// time it reaches STAGE, instead of a test sending it after a delay that a slow machine may outrun.
// MODE "parent" sends it to the parent process instead (a batch's child signalling its batch), "hang"
// raises it and then blocks for up to 60 s as a stuck library call would (the 1 s deadline must still
// hold). Stages: locked (the output folder is locked), steps (a simulation is under way), frames (the first
// frame is rendered), figures (the figures are about to be drawn: plot, run), channels (analyzing),
// experiments (tuning).
// Unset — always, outside tests — it costs one getenv per process.
namespace rotorlab {

// The command whose stages are reached (set once by app/ before the command runs).
void set_stage_command(const char* command);
void reached_stage(const char* stage);

}  // namespace rotorlab
