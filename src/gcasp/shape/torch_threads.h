// libtorch's thread count, shared by every network of gcasp (torch-free
// declarations; the definitions are in shape_model.cc).
#pragma once

namespace gcasp {

// libtorch takes its intra-op thread count from the physical cores it
// detects, one of this workplace's two on its VMs (GEMMs then run at half
// speed). Inference (every ShapeModel::Load and SegmentationModel::Load)
// uses every CPU the process may run on, unless OMP_NUM_THREADS says
// otherwise; once per process.
void UseAllCoresForTorch();
// libtorch's own count, before UseAllCoresForTorch: training runs with it,
// so that its float sums, hence the committed models, do not depend on
// whether a model was loaded before in the same process.
int TorchDefaultThreads();

// libtorch's intra-op thread count set for the object's lifetime (threads
// <= 0: TorchDefaultThreads()), the one before restored after.
class ScopedTorchThreads {
 public:
  explicit ScopedTorchThreads(int threads);
  ~ScopedTorchThreads();
  ScopedTorchThreads(const ScopedTorchThreads&) = delete;
  ScopedTorchThreads& operator=(const ScopedTorchThreads&) = delete;

 private:
  int before_;
};

}  // namespace gcasp
