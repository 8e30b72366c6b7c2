#pragma once
// A command's outputs as one unit. While an OutputBatch is open, AtomicOutput::commit()
// checks the finished temporary file and hands it to the batch instead of renaming it;
// OutputBatch::commit() renames them all once the command has succeeded. A batch that ends
// without commit() (an error, Ctrl-C) removes every temporary it holds, so a failing command
// leaves none of its new files, and the user's earlier files stay until the new set is whole.
//
//   OutputBatch batch;          // in a command, before its first output
//   ... write_heat_raster(...); write_heat_styles(...);
//   batch.commit();             // all files appear, or (on a throw) none
#include <string>

namespace heatcover {

class OutputBatch {
 public:
  OutputBatch();  // a batch opened inside another joins it (the outer one commits)
  ~OutputBatch();
  OutputBatch(const OutputBatch&) = delete;
  OutputBatch& operator=(const OutputBatch&) = delete;
  void commit();

 private:
  bool outermost_ = false;
  bool committed_ = false;
};

// Inside one, commit() moves files into place at once even while a batch is open (a stage
// that reads its own outputs back, such as run's working folder).
class ImmediateOutputs {
 public:
  ImmediateOutputs();
  ~ImmediateOutputs();
  ImmediateOutputs(const ImmediateOutputs&) = delete;
  ImmediateOutputs& operator=(const ImmediateOutputs&) = delete;
};

// Where target's content is now: its temporary file while an open batch holds it, else
// target itself (for a step that completes an output after it was written: QGIS styles).
std::string pending_path(const std::string& target);

namespace detail {
// AtomicOutput's side of the batch: true when the batch took (target, temp).
bool hand_to_batch(const std::string& target, const std::string& temp);
// Renames temp to target, or copies it to stdout for "-"; throws Error(Output).
void move_into_place(const std::string& target, const std::string& temp);
// Removes a temporary and the side files GDAL or SQLite may have left beside it.
void remove_temporary(const std::string& temp) noexcept;
void unregister_temporary(const std::string& temp) noexcept;
}  // namespace detail

}  // namespace heatcover
