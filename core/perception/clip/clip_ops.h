#ifndef VLPG_CORE_PERCEPTION_CLIP_CLIP_OPS_H_
#define VLPG_CORE_PERCEPTION_CLIP_CLIP_OPS_H_

#include <Eigen/Core>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "core/perception/clip/clip_gemm.h"
#include "core/perception/clip/clip_thread_pool.h"
#include "core/perception/clip/safetensors.h"

namespace vlpg {

// y = x * weight^T + bias, PyTorch's nn.Linear; 'weight' is out x in (packed for the GEMM
// kernels), 'bias' may be empty.
struct Linear {
  PackedMatrix weight;
  Eigen::RowVectorXf bias;
};

// PyTorch's nn.LayerNorm over the channels (eps 1e-5), computed in float32.
struct LayerNorm {
  Eigen::RowVectorXf weight;
  Eigen::RowVectorXf bias;
};

// Runs fn(begin, end) over [0, count) split into at most pool.size() and 'max_chunks' contiguous
// chunks on the threads of 'pool', the first on the calling thread. Each chunk must write
// disjoint memory.
void parallel_for(ClipThreadPool& pool, int count, const std::function<void(int, int)>& fn,
                  int max_chunks = std::numeric_limits<int>::max());
// Runs fn(begin, end) over the 'out' output columns of a GEMM split into whole panels (one
// thread per at least 32 columns) on the threads of 'pool'.
void parallel_panels(ClipThreadPool& pool, int out, const std::function<void(int, int)>& fn);

// y = epilogue(x * weight^T) for the x.rows x weight.out() row-major matrix at 'y' (rows
// 'y_stride' floats apart), the output panels split over the threads of 'pool'.
void gemm(const PackedMatrix& weight, const GemmInput& x, const GemmEpilogue& epilogue, float* y,
          std::size_t y_stride, ClipThreadPool& pool);
// The epilogue that adds the bias of 'linear' (if any), then 'activation'.
GemmEpilogue epilogue_of(const Linear& linear, Activation activation);
// 'linear' applied to each row of 'x', then 'activation' (in the GEMM's epilogue: no extra pass),
// output columns split over the threads of 'pool'.
RowMatrix apply(const Linear& linear, const RowMatrix& x, ClipThreadPool& pool,
                Activation activation = Activation::kNone);
// 'norm' applied to each row of 'x'.
RowMatrix apply(const LayerNorm& norm, const RowMatrix& x);
// x * sigmoid(1.702 x), CLIP's QuickGELU, in place.
void quick_gelu(RowMatrix& x);

// Scaled dot-product attention of 'q' (Tq x W) over 'k' and 'v' (Tk x W), split into 'heads'
// heads of W / heads channels; 'causal' lets query i see keys 0..i only. Returns Tq x W. The
// products run on the GEMM kernels of 'level' (resolved: not kAuto).
RowMatrix multi_head_attention(const Eigen::Ref<const RowMatrix>& q,
                               const Eigen::Ref<const RowMatrix>& k,
                               const Eigen::Ref<const RowMatrix>& v, int heads, bool causal,
                               ClipThreadPool& pool, SimdLevel level);

// The tensor 'name' of 'weights' as a rows x cols matrix (rows * cols values of any shape).
RowMatrix load_matrix(const TensorMap& weights, const std::string& name, int rows, int cols);
// The tensor 'name' of 'weights' as a rows x cols matrix (or its transpose), packed for 'simd'
// straight from where the map holds it.
PackedMatrix load_packed(const TensorMap& weights, const std::string& name, int rows, int cols,
                         SimdLevel simd, bool transpose = false);
// The rows x cols values of tensor 'name' where 'weights' holds them (TensorMap::share).
std::shared_ptr<const float> share_matrix(const TensorMap& weights, const std::string& name,
                                          int rows, int cols);
// The tensor 'name' of 'weights', checked to have 'size' values, as a row vector.
Eigen::RowVectorXf load_vector(const TensorMap& weights, const std::string& name, int size);
// "<prefix>.weight" (out x in) packed for 'simd' and, if 'with_bias', "<prefix>.bias".
Linear load_linear(const TensorMap& weights, const std::string& prefix, int in, int out,
                   SimdLevel simd, bool with_bias = true);
// "<prefix>.weight" and "<prefix>.bias" of length 'width'.
LayerNorm load_layer_norm(const TensorMap& weights, const std::string& prefix, int width);

}  // namespace vlpg

#endif  // VLPG_CORE_PERCEPTION_CLIP_CLIP_OPS_H_
