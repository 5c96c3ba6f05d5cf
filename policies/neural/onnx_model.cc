#include "policies/neural/onnx_model.h"

#include <onnx/onnx_pb.h>

#include <Eigen/Core>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <functional>
#include <initializer_list>
#include <limits>
#include <unordered_map>

#include "common/checked_size.h"
#include "common/error.h"
#include "common/input_file.h"
#include "common/utf8.h"
#include "policies/neural/vector_math.h"

namespace locobench::policies::neural {
namespace {

using RowMajorMatrixF = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
using Shape = std::vector<std::int64_t>;

constexpr int kMinOpset = 7;
constexpr int kMaxOpset = 21;

const std::map<std::string, OnnxModel::Op>& OperatorTable() {
  static const std::map<std::string, OnnxModel::Op> table = {
      {"Gemm", OnnxModel::Op::kGemm},       {"MatMul", OnnxModel::Op::kMatMul},   {"Add", OnnxModel::Op::kAdd},
      {"Sub", OnnxModel::Op::kSub},         {"Mul", OnnxModel::Op::kMul},         {"Div", OnnxModel::Op::kDiv},
      {"Elu", OnnxModel::Op::kElu},         {"Relu", OnnxModel::Op::kRelu},       {"Tanh", OnnxModel::Op::kTanh},
      {"Sigmoid", OnnxModel::Op::kSigmoid}, {"Split", OnnxModel::Op::kSplit},     {"Concat", OnnxModel::Op::kConcat},
      {"Slice", OnnxModel::Op::kSlice},     {"Identity", OnnxModel::Op::kIdentity}, {"Clip", OnnxModel::Op::kClip},
      {"Reshape", OnnxModel::Op::kReshape}, {"Flatten", OnnxModel::Op::kFlatten}, {"Constant", OnnxModel::Op::kConstant},
  };
  return table;
}

std::string SupportedList() {
  std::string list;
  for (const auto& [name, op] : OperatorTable()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

std::string ShapeString(const Shape& shape) {
  std::string s = "[";
  for (size_t k = 0; k < shape.size(); ++k) s += (k ? ", " : "") + std::to_string(shape[k]);
  return s + "]";
}

// Values per tensor (2^28 floats, 1 GiB): a policy network's largest is below 10^6; a shape beyond this, declared
// or computed, is an InputError naming the tensor or node, before anything is allocated.
constexpr std::int64_t kMaxTensorElements = std::int64_t{1} << 28;

// A shape no tensor may have: a negative dim, or more than kMaxTensorElements values. Thrown where the shape is
// computed (Numel knows no file or node) and turned into an InputError naming the node or tensor.
struct ShapeTooLarge : std::runtime_error {
  explicit ShapeTooLarge(const Shape& shape)
      : std::runtime_error("shape " + ShapeString(shape) + " has a negative dim or more than " +
                           std::to_string(kMaxTensorElements) + " elements (the 1 GiB limit per tensor)") {}
};

std::int64_t Numel(const Shape& shape) {
  const std::optional<std::int64_t> n = CheckedProduct(shape, kMaxTensorElements);
  if (!n) throw ShapeTooLarge(shape);
  return *n;
}

// Evaluation context for error messages: which model, which node.
struct NodeContext {
  const std::string& source;
  const OnnxModel::Node& node;
  [[noreturn]] void Fail(const std::string& message) const {
    throw InputError(source, "node '" + node.name + "' (" + node.op_type + ")", message);
  }
};

// Checks a condition; the message is built only when it fails (these checks run on every call).
#define LOCO_NODE_REQUIRE(ctx, condition, message) \
  do {                                             \
    if (!(condition)) (ctx).Fail(message);         \
  } while (false)

std::int64_t NormaliseAxis(const NodeContext& ctx, std::int64_t axis, size_t rank) {
  const auto r = static_cast<std::int64_t>(rank);
  if (axis < 0) axis += r;
  LOCO_NODE_REQUIRE(ctx, axis >= 0 && axis < r, "axis out of range for rank " + std::to_string(rank));
  return axis;
}

// Gives t the type and the shape already in t->shape, resizing its storage (which is kept between calls).
void ResizeStorage(Tensor* t, Tensor::Type type) {
  t->type = type;
  const auto n = static_cast<size_t>(Numel(t->shape));
  if (type == Tensor::Type::kFloat) {
    t->f.resize(n);
    t->i.clear();
  } else {
    t->i.resize(n);
    t->f.clear();
  }
}

void SetShape(Tensor* t, Tensor::Type type, const Shape& shape) {
  t->shape = shape;
  ResizeStorage(t, type);
}

// For shapes written in place ({m, n}): assigning the list reuses t->shape's storage, so a call allocates nothing.
void SetShape(Tensor* t, Tensor::Type type, std::initializer_list<std::int64_t> shape) {
  t->shape.assign(shape);
  ResizeStorage(t, type);
}

const Tensor& RequireFloat(const NodeContext& ctx, const Tensor* t, const char* what) {
  LOCO_NODE_REQUIRE(ctx, t != nullptr, std::string("missing input ") + what);
  LOCO_NODE_REQUIRE(ctx, t->type == Tensor::Type::kFloat, std::string("input ") + what + " must be float32");
  return *t;
}

std::vector<std::int64_t> RequireInts(const NodeContext& ctx, const Tensor* t, const char* what) {
  LOCO_NODE_REQUIRE(ctx, t != nullptr, std::string("missing input ") + what);
  LOCO_NODE_REQUIRE(ctx, t->type == Tensor::Type::kInt64, std::string("input ") + what + " must be an int64 tensor");
  return t->i;
}

// Multidirectional (numpy) broadcasting of a binary float operation.
template <typename F>
void Broadcast(const NodeContext& ctx, const Tensor& a, const Tensor& b, Tensor* out, F f) {
  const size_t rank = std::max(a.shape.size(), b.shape.size());
  Shape shape(rank, 1);
  Shape a_dims(rank, 1), b_dims(rank, 1);
  std::copy(a.shape.begin(), a.shape.end(), a_dims.begin() + static_cast<std::ptrdiff_t>(rank - a.shape.size()));
  std::copy(b.shape.begin(), b.shape.end(), b_dims.begin() + static_cast<std::ptrdiff_t>(rank - b.shape.size()));
  for (size_t k = 0; k < rank; ++k) {
    LOCO_NODE_REQUIRE(ctx, a_dims[k] == b_dims[k] || a_dims[k] == 1 || b_dims[k] == 1,
                "shapes " + ShapeString(a.shape) + " and " + ShapeString(b.shape) + " do not broadcast");
    shape[k] = std::max(a_dims[k], b_dims[k]);
  }
  SetShape(out, Tensor::Type::kFloat, shape);
  const std::int64_t n = Numel(shape);
  float* y = out->f.data();
  const float* x0 = a.f.data();
  const float* x1 = b.f.data();
  // Fast paths: same element count (e.g. [1, 48] with [48]) or a scalar operand.
  if (a.numel() == n && b.numel() == n) {
    for (std::int64_t k = 0; k < n; ++k) y[k] = f(x0[k], x1[k]);
    return;
  }
  if (b.numel() == 1 && a.numel() == n) {
    for (std::int64_t k = 0; k < n; ++k) y[k] = f(x0[k], x1[0]);
    return;
  }
  if (a.numel() == 1 && b.numel() == n) {
    for (std::int64_t k = 0; k < n; ++k) y[k] = f(x0[0], x1[k]);
    return;
  }
  // General case: strides with 0 on broadcast dims.
  Shape a_stride(rank, 0), b_stride(rank, 0);
  std::int64_t sa = 1, sb = 1;
  for (size_t k = rank; k-- > 0;) {
    a_stride[k] = a_dims[k] == 1 ? 0 : sa;
    b_stride[k] = b_dims[k] == 1 ? 0 : sb;
    sa *= a_dims[k];
    sb *= b_dims[k];
  }
  for (std::int64_t lin = 0; lin < n; ++lin) {
    std::int64_t rem = lin, ia = 0, ib = 0;
    for (size_t k = rank; k-- > 0;) {
      const std::int64_t idx = rem % shape[k];
      rem /= shape[k];
      ia += idx * a_stride[k];
      ib += idx * b_stride[k];
    }
    y[lin] = f(x0[ia], x1[ib]);
  }
}

// The float input of a one-input operator, with `out` shaped like it.
const Tensor& UnaryOperand(const NodeContext& ctx, const Tensor* in, Tensor* out) {
  const Tensor& x = RequireFloat(ctx, in, "X");
  SetShape(out, Tensor::Type::kFloat, x.shape);
  return x;
}

template <typename F>
void Unary(const NodeContext& ctx, const Tensor* in, Tensor* out, F f) {
  const Tensor& x = UnaryOperand(ctx, in, out);
  const std::int64_t n = x.numel();
  for (std::int64_t k = 0; k < n; ++k) out->f[static_cast<size_t>(k)] = f(x.f[static_cast<size_t>(k)]);
}

// Copies `in` into `out` as is (values of either type) with a new shape.
void CopyReshaped(const Tensor& in, const Shape& shape, Tensor* out) {
  SetShape(out, in.type, shape);
  if (in.type == Tensor::Type::kFloat) {
    std::copy(in.f.begin(), in.f.end(), out->f.begin());
  } else {
    std::copy(in.i.begin(), in.i.end(), out->i.begin());
  }
}

// Copies the block [outer, axis range, inner] of `in` (rows `outer` × `len·inner` contiguous chunks).
void CopyChunks(const Tensor& in, std::int64_t outer, std::int64_t in_row, std::int64_t in_offset, std::int64_t len,
                Tensor* out, std::int64_t out_row, std::int64_t out_offset) {
  for (std::int64_t o = 0; o < outer; ++o) {
    const std::int64_t src = o * in_row + in_offset;
    const std::int64_t dst = o * out_row + out_offset;
    if (in.type == Tensor::Type::kFloat) {
      std::copy_n(in.f.begin() + src, len, out->f.begin() + dst);
    } else {
      std::copy_n(in.i.begin() + src, len, out->i.begin() + dst);
    }
  }
}

void EvalGemm(const NodeContext& ctx, const std::vector<const Tensor*>& in, Tensor* out) {
  const OnnxModel::Node& node = ctx.node;
  const Tensor& a = RequireFloat(ctx, in[0], "A");
  const Tensor& b = RequireFloat(ctx, in.size() > 1 ? in[1] : nullptr, "B");
  LOCO_NODE_REQUIRE(ctx, a.shape.size() == 2 && b.shape.size() == 2,
              "A and B must be matrices, got " + ShapeString(a.shape) + " and " + ShapeString(b.shape));
  const Eigen::Map<const RowMajorMatrixF> A(a.f.data(), a.shape[0], a.shape[1]);
  const Eigen::Map<const RowMajorMatrixF> B(b.f.data(), b.shape[0], b.shape[1]);
  const std::int64_t m = node.trans_a ? a.shape[1] : a.shape[0];
  const std::int64_t k = node.trans_a ? a.shape[0] : a.shape[1];
  const std::int64_t kb = node.trans_b ? b.shape[1] : b.shape[0];
  const std::int64_t n = node.trans_b ? b.shape[0] : b.shape[1];
  LOCO_NODE_REQUIRE(ctx, k == kb, "inner dimensions differ: A " + ShapeString(a.shape) + ", B " + ShapeString(b.shape) +
                           (node.trans_b ? " (transB)" : ""));
  SetShape(out, Tensor::Type::kFloat, {m, n});
  Eigen::Map<RowMajorMatrixF> Y(out->f.data(), m, n);
  const Tensor* c = in.size() > 2 ? in[2] : nullptr;
  if (!node.packed_b.empty() && !node.trans_a) {
    // The usual layer y = x·Wᵀ + b: the bias goes into the product's accumulators, saving a pass over y.
    const bool fuse_bias = c != nullptr && c->type == Tensor::Type::kFloat && node.alpha == 1.0f &&
                           node.beta == 1.0f && c->numel() == n &&
                           (c->shape.size() == 1 || (c->shape.size() == 2 && c->shape[0] == 1));
    node.packed_b.Multiply(a.f.data(), m, fuse_bias ? c->f.data() : nullptr, out->f.data());
    if (fuse_bias) return;
  } else if (!node.trans_a && !node.trans_b) {
    Y.noalias() = A * B;
  } else if (!node.trans_a && node.trans_b) {
    Y.noalias() = A * B.transpose();
  } else if (node.trans_a && !node.trans_b) {
    Y.noalias() = A.transpose() * B;
  } else {
    Y.noalias() = A.transpose() * B.transpose();
  }
  if (node.alpha != 1.0f) Y *= node.alpha;
  if (c != nullptr && node.beta != 0.0f) {
    LOCO_NODE_REQUIRE(ctx, c->type == Tensor::Type::kFloat, "C must be float32");
    // C broadcasts unidirectionally to (M, N): scalar, (N), (1, N), (M, 1) or (M, N).
    const Shape& cs = c->shape;
    const std::int64_t c_rows = cs.size() == 2 ? cs[0] : 1;
    const std::int64_t c_cols = cs.empty() ? 1 : cs.back();
    LOCO_NODE_REQUIRE(ctx, cs.size() <= 2 && (c_rows == 1 || c_rows == m) && (c_cols == 1 || c_cols == n),
                "C " + ShapeString(cs) + " does not broadcast to " + ShapeString({m, n}));
    for (std::int64_t r = 0; r < m; ++r) {
      for (std::int64_t col = 0; col < n; ++col) {
        const std::int64_t idx = (c_rows == 1 ? 0 : r) * c_cols + (c_cols == 1 ? 0 : col);
        Y(r, col) += node.beta * c->f[static_cast<size_t>(idx)];
      }
    }
  }
}

void EvalMatMul(const NodeContext& ctx, const std::vector<const Tensor*>& in, Tensor* out) {
  const Tensor& a = RequireFloat(ctx, in[0], "A");
  const Tensor& b = RequireFloat(ctx, in.size() > 1 ? in[1] : nullptr, "B");
  // numpy matmul: a 1-D A is a row vector and a 1-D B a column vector; the added dim is dropped again.
  Shape as = a.shape, bs = b.shape;
  const bool a_vec = as.size() == 1, b_vec = bs.size() == 1;
  if (a_vec) as.insert(as.begin(), 1);
  if (b_vec) bs.push_back(1);
  LOCO_NODE_REQUIRE(ctx, !as.empty() && !bs.empty(), "scalar operands are not matrices");
  const std::int64_t m = as[as.size() - 2], k = as.back();
  const std::int64_t kb = bs[bs.size() - 2], n = bs.back();
  LOCO_NODE_REQUIRE(ctx, k == kb, "inner dimensions differ: " + ShapeString(a.shape) + " × " + ShapeString(b.shape));
  const Shape a_batch(as.begin(), as.end() - 2), b_batch(bs.begin(), bs.end() - 2);
  const std::int64_t a_count = Numel(a_batch), b_count = Numel(b_batch);
  LOCO_NODE_REQUIRE(ctx, b_count == 1 || a_batch == b_batch || a_count == 1,
              "batch dims of " + ShapeString(a.shape) + " and " + ShapeString(b.shape) + " are not supported");
  Shape shape = a_count >= b_count ? a_batch : b_batch;
  if (!a_vec) shape.push_back(m);
  if (!b_vec) shape.push_back(n);
  SetShape(out, Tensor::Type::kFloat, shape);
  const std::int64_t count = std::max(a_count, b_count);
  if (!ctx.node.packed_b.empty() && b_count == 1) {
    ctx.node.packed_b.Multiply(a.f.data(), a_count * m, nullptr, out->f.data());
    return;
  }
  for (std::int64_t batch = 0; batch < count; ++batch) {
    const float* pa = a.f.data() + (a_count == 1 ? 0 : batch * m * k);
    const float* pb = b.f.data() + (b_count == 1 ? 0 : batch * k * n);
    const Eigen::Map<const RowMajorMatrixF> A(pa, m, k);
    const Eigen::Map<const RowMajorMatrixF> B(pb, k, n);
    Eigen::Map<RowMajorMatrixF> Y(out->f.data() + batch * m * n, m, n);
    Y.noalias() = A * B;
  }
}

void EvalSplit(const NodeContext& ctx, int opset, const std::vector<const Tensor*>& in,
               const std::vector<Tensor*>& outs) {
  const OnnxModel::Node& node = ctx.node;
  LOCO_NODE_REQUIRE(ctx, in[0] != nullptr, "missing input");
  const Tensor& x = *in[0];
  const std::int64_t axis = NormaliseAxis(ctx, node.axis, x.shape.size());
  const std::int64_t dim = x.shape[static_cast<size_t>(axis)];
  const auto parts = static_cast<std::int64_t>(outs.size());
  std::vector<std::int64_t> sizes;
  if (opset >= 13 && in.size() > 1 && in[1] != nullptr) {
    sizes = RequireInts(ctx, in[1], "split");
  } else if (!node.ints_a.empty()) {
    sizes = node.ints_a;  // opset < 13 `split` attribute
  } else if (opset >= 18 && dim % parts != 0) {
    // opset 18 num_outputs: equal chunks of ceil(dim / n), the last one smaller.
    const std::int64_t chunk = (dim + parts - 1) / parts;
    for (std::int64_t p = 0; p < parts; ++p) sizes.push_back(std::min(chunk, dim - p * chunk));
  } else {
    LOCO_NODE_REQUIRE(ctx, dim % parts == 0, "axis length " + std::to_string(dim) + " does not split into " +
                                      std::to_string(parts) + " equal parts");
    sizes.assign(static_cast<size_t>(parts), dim / parts);
  }
  LOCO_NODE_REQUIRE(ctx, static_cast<std::int64_t>(sizes.size()) == parts, "split sizes do not match the number of outputs");
  std::int64_t total = 0;
  for (std::int64_t s : sizes) {
    LOCO_NODE_REQUIRE(ctx, s >= 0, "negative split size");
    total += s;
  }
  LOCO_NODE_REQUIRE(ctx, total == dim, "split sizes add up to " + std::to_string(total) + ", axis length is " +
                                std::to_string(dim));
  const std::int64_t outer = Numel(Shape(x.shape.begin(), x.shape.begin() + axis));
  const std::int64_t inner = Numel(Shape(x.shape.begin() + axis + 1, x.shape.end()));
  std::int64_t offset = 0;
  for (size_t p = 0; p < outs.size(); ++p) {
    Shape shape = x.shape;
    shape[static_cast<size_t>(axis)] = sizes[p];
    SetShape(outs[p], x.type, shape);
    CopyChunks(x, outer, dim * inner, offset * inner, sizes[p] * inner, outs[p], sizes[p] * inner, 0);
    offset += sizes[p];
  }
}

void EvalConcat(const NodeContext& ctx, const std::vector<const Tensor*>& in, Tensor* out) {
  LOCO_NODE_REQUIRE(ctx, !in.empty() && in[0] != nullptr, "no inputs");
  const Tensor& first = *in[0];
  const std::int64_t axis = NormaliseAxis(ctx, ctx.node.axis, first.shape.size());
  Shape shape = first.shape;
  std::int64_t total = 0;
  for (const Tensor* t : in) {
    LOCO_NODE_REQUIRE(ctx, t != nullptr && t->type == first.type && t->shape.size() == first.shape.size(),
                "inputs differ in type or rank");
    for (size_t k = 0; k < shape.size(); ++k) {
      LOCO_NODE_REQUIRE(ctx, static_cast<std::int64_t>(k) == axis || t->shape[k] == first.shape[k],
                  "input shapes " + ShapeString(first.shape) + " and " + ShapeString(t->shape) +
                      " differ off the concatenation axis");
    }
    total += t->shape[static_cast<size_t>(axis)];
  }
  shape[static_cast<size_t>(axis)] = total;
  SetShape(out, first.type, shape);
  const std::int64_t outer = Numel(Shape(shape.begin(), shape.begin() + axis));
  const std::int64_t inner = Numel(Shape(shape.begin() + axis + 1, shape.end()));
  std::int64_t offset = 0;
  for (const Tensor* t : in) {
    const std::int64_t len = t->shape[static_cast<size_t>(axis)] * inner;
    CopyChunks(*t, outer, len, 0, len, out, total * inner, offset);
    offset += len;
  }
}

void EvalSlice(const NodeContext& ctx, int opset, const std::vector<const Tensor*>& in, Tensor* out) {
  const OnnxModel::Node& node = ctx.node;
  LOCO_NODE_REQUIRE(ctx, in[0] != nullptr, "missing input");
  const Tensor& x = *in[0];
  std::vector<std::int64_t> starts, ends, axes, steps;
  if (opset >= 10) {
    starts = RequireInts(ctx, in.size() > 1 ? in[1] : nullptr, "starts");
    ends = RequireInts(ctx, in.size() > 2 ? in[2] : nullptr, "ends");
    if (in.size() > 3 && in[3] != nullptr) axes = RequireInts(ctx, in[3], "axes");
    if (in.size() > 4 && in[4] != nullptr) steps = RequireInts(ctx, in[4], "steps");
  } else {
    starts = node.ints_a;
    ends = node.ints_b;
    axes = node.ints_c;
  }
  LOCO_NODE_REQUIRE(ctx, starts.size() == ends.size(), "starts and ends differ in length");
  if (axes.empty()) {
    for (size_t k = 0; k < starts.size(); ++k) axes.push_back(static_cast<std::int64_t>(k));
  }
  if (steps.empty()) steps.assign(starts.size(), 1);
  LOCO_NODE_REQUIRE(ctx, axes.size() == starts.size() && steps.size() == starts.size(), "axes or steps differ in length");
  const size_t rank = x.shape.size();
  Shape begin(rank, 0), step(rank, 1), shape = x.shape;
  for (size_t k = 0; k < starts.size(); ++k) {
    const auto axis = static_cast<size_t>(NormaliseAxis(ctx, axes[k], rank));
    const std::int64_t dim = x.shape[axis];
    const std::int64_t s = steps[k];
    LOCO_NODE_REQUIRE(ctx, s != 0, "step 0");
    std::int64_t b = starts[k], e = ends[k];
    if (b < 0) b += dim;
    if (e < 0) e += dim;
    if (s > 0) {
      b = std::clamp<std::int64_t>(b, 0, dim);
      e = std::clamp<std::int64_t>(e, 0, dim);
      shape[axis] = e > b ? (e - b + s - 1) / s : 0;
    } else {
      b = std::clamp<std::int64_t>(b, 0, dim - 1);
      e = std::clamp<std::int64_t>(e, -1, dim - 1);
      shape[axis] = b > e ? (b - e - s - 1) / (-s) : 0;
    }
    begin[axis] = b;
    step[axis] = s;
  }
  SetShape(out, x.type, shape);
  Shape in_stride(rank, 1);
  for (size_t k = rank; k-- > 1;) in_stride[k - 1] = in_stride[k] * x.shape[k];
  const std::int64_t n = Numel(shape);
  // With step 1 on the last axis each output row is one contiguous run of the input: copy it whole (a policy that
  // slices its observation per call would otherwise pay the index arithmetic per value).
  const std::int64_t run = rank > 0 && step[rank - 1] == 1 ? shape[rank - 1] : 1;
  for (std::int64_t lin = 0; lin < n; lin += run) {
    std::int64_t rem = lin, src = 0;
    for (size_t k = rank; k-- > 0;) {
      const std::int64_t idx = rem % shape[k];
      rem /= shape[k];
      src += (begin[k] + idx * step[k]) * in_stride[k];
    }
    if (x.type == Tensor::Type::kFloat) {
      std::copy_n(x.f.begin() + src, run, out->f.begin() + lin);
    } else {
      std::copy_n(x.i.begin() + src, run, out->i.begin() + lin);
    }
  }
}

void EvalReshape(const NodeContext& ctx, const std::vector<const Tensor*>& in, Tensor* out) {
  LOCO_NODE_REQUIRE(ctx, in[0] != nullptr, "missing input");
  const Tensor& x = *in[0];
  std::vector<std::int64_t> target = RequireInts(ctx, in.size() > 1 ? in[1] : nullptr, "shape");
  int infer = -1;
  Shape known_dims;
  for (size_t k = 0; k < target.size(); ++k) {
    if (target[k] == 0 && !ctx.node.allow_zero) {
      LOCO_NODE_REQUIRE(ctx, k < x.shape.size(), "shape copies a dim the input lacks");
      target[k] = x.shape[k];
    }
    if (target[k] == -1) {
      LOCO_NODE_REQUIRE(ctx, infer < 0, "more than one -1 in shape");
      infer = static_cast<int>(k);
    } else {
      LOCO_NODE_REQUIRE(ctx, target[k] >= 0, "negative dim in shape");
      known_dims.push_back(target[k]);
    }
  }
  const std::int64_t known = Numel(known_dims);  // checked: the dims are the model's data
  if (infer >= 0) {
    LOCO_NODE_REQUIRE(ctx, known > 0 && x.numel() % known == 0, "cannot infer the -1 dim");
    target[static_cast<size_t>(infer)] = x.numel() / known;
  }
  LOCO_NODE_REQUIRE(ctx, Numel(target) == x.numel(),
              "cannot reshape " + ShapeString(x.shape) + " to " + ShapeString(target));
  CopyReshaped(x, target, out);
}

void EvalClip(const NodeContext& ctx, int opset, const std::vector<const Tensor*>& in, Tensor* out) {
  float lo = ctx.node.clip_min, hi = ctx.node.clip_max;
  if (opset >= 11) {
    lo = std::numeric_limits<float>::lowest();
    hi = std::numeric_limits<float>::max();
    for (size_t k = 1; k <= 2; ++k) {
      if (in.size() > k && in[k] != nullptr) {
        const Tensor& bound = RequireFloat(ctx, in[k], k == 1 ? "min" : "max");
        LOCO_NODE_REQUIRE(ctx, bound.numel() == 1, "min and max must be scalars");
        (k == 1 ? lo : hi) = bound.f[0];
      }
    }
  }
  Unary(ctx, in[0], out, [lo, hi](float v) { return std::min(std::max(v, lo), hi); });
}

void EvalNodeUnchecked(const NodeContext& ctx, int opset, const std::vector<const Tensor*>& in,
                       const std::vector<Tensor*>& outs) {
  const OnnxModel::Node& node = ctx.node;
  using Op = OnnxModel::Op;
  Tensor* out = outs[0];
  switch (node.op) {
    case Op::kGemm:
      EvalGemm(ctx, in, out);
      break;
    case Op::kMatMul:
      EvalMatMul(ctx, in, out);
      break;
    case Op::kAdd:
    case Op::kSub:
    case Op::kMul:
    case Op::kDiv: {
      LOCO_NODE_REQUIRE(ctx, in.size() == 2, "needs two inputs");
      const Tensor& a = RequireFloat(ctx, in[0], "A");
      const Tensor& b = RequireFloat(ctx, in[1], "B");
      if (node.op == Op::kAdd) Broadcast(ctx, a, b, out, [](float x, float y) { return x + y; });
      if (node.op == Op::kSub) Broadcast(ctx, a, b, out, [](float x, float y) { return x - y; });
      if (node.op == Op::kMul) Broadcast(ctx, a, b, out, [](float x, float y) { return x * y; });
      if (node.op == Op::kDiv) Broadcast(ctx, a, b, out, [](float x, float y) { return x / y; });
      break;
    }
    case Op::kElu: {
      const Tensor& x = UnaryOperand(ctx, in[0], out);
      EluArray(x.f.data(), x.numel(), node.alpha, out->f.data());
      break;
    }
    case Op::kRelu:
      Unary(ctx, in[0], out, [](float v) { return v > 0.0f ? v : 0.0f; });
      break;
    case Op::kTanh: {
      const Tensor& x = UnaryOperand(ctx, in[0], out);
      TanhArray(x.f.data(), x.numel(), out->f.data());
      break;
    }
    case Op::kSigmoid: {
      const Tensor& x = UnaryOperand(ctx, in[0], out);
      SigmoidArray(x.f.data(), x.numel(), out->f.data());
      break;
    }
    case Op::kSplit:
      EvalSplit(ctx, opset, in, outs);
      break;
    case Op::kConcat:
      EvalConcat(ctx, in, out);
      break;
    case Op::kSlice:
      EvalSlice(ctx, opset, in, out);
      break;
    case Op::kIdentity:
      LOCO_NODE_REQUIRE(ctx, in[0] != nullptr, "missing input");
      CopyReshaped(*in[0], in[0]->shape, out);
      break;
    case Op::kClip:
      EvalClip(ctx, opset, in, out);
      break;
    case Op::kReshape:
      EvalReshape(ctx, in, out);
      break;
    case Op::kFlatten: {
      LOCO_NODE_REQUIRE(ctx, in[0] != nullptr, "missing input");
      const Shape& s = in[0]->shape;
      std::int64_t axis = node.axis;
      if (axis < 0) axis += static_cast<std::int64_t>(s.size());
      LOCO_NODE_REQUIRE(ctx, axis >= 0 && axis <= static_cast<std::int64_t>(s.size()), "axis out of range");
      const std::int64_t rows = Numel(Shape(s.begin(), s.begin() + axis));
      CopyReshaped(*in[0], {rows, rows == 0 ? 0 : in[0]->numel() / rows}, out);
      break;
    }
    case Op::kConstant:
      ctx.Fail("Constant nodes are folded at load time");
  }
}

void EvalNode(const std::string& source, int opset, const OnnxModel::Node& node, const std::vector<const Tensor*>& in,
              const std::vector<Tensor*>& outs) {
  const NodeContext ctx{source, node};
  try {
    EvalNodeUnchecked(ctx, opset, in, outs);
  } catch (const ShapeTooLarge& error) {
    ctx.Fail(error.what());
  }
}

// ---- Parsing -------------------------------------------------------------------------------------------------------

template <typename T>
void ReadRaw(const std::string& raw, std::vector<T>* out) {
  static_assert(std::endian::native == std::endian::little, "ONNX raw_data is little-endian");
  out->resize(raw.size() / sizeof(T));
  std::memcpy(out->data(), raw.data(), out->size() * sizeof(T));
}

Tensor ParseTensor(const onnx::TensorProto& proto, const std::string& source, const std::string& field) {
  if (proto.data_location() == onnx::TensorProto::EXTERNAL) {
    throw InputError(source, field, "tensor '" + proto.name() + "' uses external data, which is not supported");
  }
  Tensor t;
  t.shape.assign(proto.dims().begin(), proto.dims().end());
  std::int64_t n = 0;
  try {
    n = Numel(t.shape);
  } catch (const ShapeTooLarge& error) {
    throw InputError(source, field, "tensor '" + proto.name() + "': " + error.what());
  }
  switch (proto.data_type()) {
    case onnx::TensorProto::FLOAT:
      t.type = Tensor::Type::kFloat;
      if (proto.has_raw_data()) {
        ReadRaw(proto.raw_data(), &t.f);
      } else {
        t.f.assign(proto.float_data().begin(), proto.float_data().end());
      }
      break;
    case onnx::TensorProto::DOUBLE: {
      t.type = Tensor::Type::kFloat;
      std::vector<double> d;
      if (proto.has_raw_data()) {
        ReadRaw(proto.raw_data(), &d);
      } else {
        d.assign(proto.double_data().begin(), proto.double_data().end());
      }
      t.f.assign(d.begin(), d.end());
      break;
    }
    case onnx::TensorProto::INT64:
      t.type = Tensor::Type::kInt64;
      if (proto.has_raw_data()) {
        ReadRaw(proto.raw_data(), &t.i);
      } else {
        t.i.assign(proto.int64_data().begin(), proto.int64_data().end());
      }
      break;
    case onnx::TensorProto::INT32: {
      t.type = Tensor::Type::kInt64;
      std::vector<std::int32_t> d;
      if (proto.has_raw_data()) {
        ReadRaw(proto.raw_data(), &d);
      } else {
        d.assign(proto.int32_data().begin(), proto.int32_data().end());
      }
      t.i.assign(d.begin(), d.end());
      break;
    }
    default:
      throw InputError(source, field, "tensor '" + proto.name() + "' has data type " +
                                          std::to_string(proto.data_type()) +
                                          "; supported are float, double, int32 and int64");
  }
  if (t.numel() != n) {
    throw InputError(source, field, "tensor '" + proto.name() + "' holds " + std::to_string(t.numel()) +
                                        " values for shape " + ShapeString(t.shape));
  }
  return t;
}

TensorInfo ParseValueInfo(const onnx::ValueInfoProto& info, const std::string& source, const std::string& field) {
  TensorInfo t;
  t.name = info.name();
  if (!info.type().has_tensor_type()) throw InputError(source, field, "'" + t.name + "' is not a tensor");
  const auto& tensor_type = info.type().tensor_type();
  if (tensor_type.elem_type() != onnx::TensorProto::FLOAT) {
    throw InputError(source, field, "'" + t.name + "' has element type " + std::to_string(tensor_type.elem_type()) +
                                        "; graph inputs and outputs must be float32");
  }
  for (const auto& dim : tensor_type.shape().dim()) {
    if (dim.has_dim_value() && dim.dim_value() < 0) {
      throw InputError(source, field, "'" + t.name + "' has a negative dim " + std::to_string(dim.dim_value()));
    }
    t.shape.push_back(dim.has_dim_value() ? dim.dim_value() : -1);
  }
  Shape known = t.shape;  // a symbolic dim is 1 here, as in TensorInfo::numel
  for (std::int64_t& d : known) d = d < 0 ? 1 : d;
  if (!CheckedProduct(known, kMaxTensorElements)) {
    throw InputError(source, field, "'" + t.name + "': " + ShapeTooLarge(t.shape).what());
  }
  return t;
}

}  // namespace

std::int64_t Tensor::numel() const { return static_cast<std::int64_t>(type == Type::kFloat ? f.size() : i.size()); }

std::int64_t TensorInfo::numel() const {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d < 0 ? 1 : d;
  return n;
}

int OnnxModel::FindInput(const std::string& name) const {
  for (size_t k = 0; k < inputs_.size(); ++k) {
    if (inputs_[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

int OnnxModel::FindOutput(const std::string& name) const {
  for (size_t k = 0; k < outputs_.size(); ++k) {
    if (outputs_[k].name == name) return static_cast<int>(k);
  }
  return -1;
}

const Tensor* OnnxModel::FindConstant(const std::string& name) const {
  for (size_t v = 0; v < value_names_.size(); ++v) {
    if (value_names_[v] == name && is_constant_[v]) return &constants_[v];
  }
  return nullptr;
}

std::shared_ptr<const OnnxModel> OnnxModel::Load(const std::string& path) {
  return FromBytes(ReadInputFile(path, "the ONNX file"), path);
}

std::shared_ptr<const OnnxModel> OnnxModel::FromBytes(const std::string& bytes, const std::string& source) {
  onnx::ModelProto proto;
  if (bytes.empty() || !proto.ParseFromString(bytes)) {
    throw InputError(source, "", "not a valid ONNX model (protobuf parsing failed)");
  }
  if (!proto.has_graph() || proto.graph().node_size() == 0) {
    throw InputError(source, "graph", "the model has no graph or no nodes (not an ONNX model?)");
  }
  auto model = std::shared_ptr<OnnxModel>(new OnnxModel());
  model->source_ = source;
  model->ir_version_ = proto.ir_version();
  model->producer_ = proto.producer_name() + (proto.producer_version().empty() ? "" : " " + proto.producer_version());
  // ONNX's strings are UTF-8 (protobuf `string`); names reach `policy inspect --json` and results.json.
  CheckUtf8(model->producer_, source, "producer_name");
  for (const auto& opset : proto.opset_import()) {
    if (opset.domain().empty() || opset.domain() == "ai.onnx") model->opset_ = static_cast<int>(opset.version());
  }
  if (model->opset_ < kMinOpset || model->opset_ > kMaxOpset) {
    throw InputError(source, "opset_import",
                     "default-domain opset " + std::to_string(model->opset_) + " is outside the supported " +
                         std::to_string(kMinOpset) + "–" + std::to_string(kMaxOpset));
  }
  const onnx::GraphProto& graph = proto.graph();

  std::unordered_map<std::string, int> value_index;
  auto new_value = [&](const std::string& name) {
    CheckUtf8(name, source, "graph (a value name)");
    const int index = static_cast<int>(model->value_names_.size());
    value_index[name] = index;
    model->value_names_.push_back(name);
    model->constants_.emplace_back();
    model->is_constant_.push_back(false);
    return index;
  };

  for (const auto& init : graph.initializer()) {
    const int v = new_value(init.name());
    model->constants_[static_cast<size_t>(v)] = ParseTensor(init, source, "initializer '" + init.name() + "'");
    model->is_constant_[static_cast<size_t>(v)] = true;
    if (model->constants_[static_cast<size_t>(v)].type == Tensor::Type::kFloat) {
      model->num_parameters_ += model->constants_[static_cast<size_t>(v)].numel();
    }
  }
  for (const auto& input : graph.input()) {
    if (value_index.count(input.name())) continue;  // IR < 4 lists initializers as inputs too
    model->inputs_.push_back(ParseValueInfo(input, source, "input '" + input.name() + "'"));
    model->input_values_.push_back(new_value(input.name()));
  }
  if (model->inputs_.empty()) throw InputError(source, "graph.input", "the graph has no inputs");

  const auto& table = OperatorTable();
  for (int k = 0; k < graph.node_size(); ++k) {
    const onnx::NodeProto& proto_node = graph.node(k);
    Node node;
    // Unnamed nodes are named by position ("#3"); built with append, as `"#" + to_string` trips GCC 12's -Wrestrict.
    if (proto_node.name().empty()) {
      node.name = "#";
      node.name.append(std::to_string(k));
    } else {
      node.name = proto_node.name();
    }
    node.op_type = proto_node.op_type();
    CheckUtf8(node.name, source, "graph.node[" + std::to_string(k) + "].name");
    CheckUtf8(node.op_type, source, "graph.node[" + std::to_string(k) + "].op_type");
    model->operator_counts_[node.op_type] += 1;
    const std::string field = "node '" + node.name + "' (" + node.op_type + ")";
    const bool default_domain = proto_node.domain().empty() || proto_node.domain() == "ai.onnx";
    const auto op = table.find(node.op_type);
    if (!default_domain || op == table.end()) {
      throw InputError(source, field, "unsupported operator " +
                                          (default_domain ? "" : proto_node.domain() + ".") + node.op_type +
                                          "; the evaluator supports " + SupportedList());
    }
    node.op = op->second;
    // Defaults per the ONNX operator specs.
    if (node.op == Op::kFlatten) node.axis = 1;
    if (node.op == Op::kSplit || node.op == Op::kConcat) node.axis = 0;
    Tensor constant_value;
    bool has_constant_value = false;
    for (const auto& attr : proto_node.attribute()) {
      const std::string& a = attr.name();
      if (a == "alpha") node.alpha = attr.f();
      else if (a == "beta") node.beta = attr.f();
      else if (a == "transA") node.trans_a = attr.i() != 0;
      else if (a == "transB") node.trans_b = attr.i() != 0;
      else if (a == "axis") node.axis = attr.i();
      else if (a == "allowzero") node.allow_zero = attr.i() != 0;
      else if (a == "split" || a == "starts") node.ints_a.assign(attr.ints().begin(), attr.ints().end());
      else if (a == "ends") node.ints_b.assign(attr.ints().begin(), attr.ints().end());
      else if (a == "axes") node.ints_c.assign(attr.ints().begin(), attr.ints().end());
      else if (a == "min") node.clip_min = attr.f();
      else if (a == "max") node.clip_max = attr.f();
      else if (node.op == Op::kConstant) {
        has_constant_value = true;
        if (a == "value") {
          constant_value = ParseTensor(attr.t(), source, field);
        } else if (a == "value_float") {
          constant_value = Tensor{Tensor::Type::kFloat, {}, {attr.f()}, {}};
        } else if (a == "value_floats") {
          constant_value = Tensor{Tensor::Type::kFloat, {attr.floats_size()},
                                  std::vector<float>(attr.floats().begin(), attr.floats().end()), {}};
        } else if (a == "value_int") {
          constant_value = Tensor{Tensor::Type::kInt64, {}, {}, {attr.i()}};
        } else if (a == "value_ints") {
          constant_value = Tensor{Tensor::Type::kInt64, {attr.ints_size()}, {},
                                  std::vector<std::int64_t>(attr.ints().begin(), attr.ints().end())};
        } else {
          throw InputError(source, field, "unsupported Constant attribute '" + a + "'");
        }
      } else if (a == "num_outputs" || a == "keepdims" || a == "consumed_inputs") {
        // num_outputs (Split 18) equals the number of outputs, which is what the evaluator uses.
      } else {
        throw InputError(source, field, "unsupported attribute '" + a + "'");
      }
    }
    bool all_constant = true;
    for (const std::string& in : proto_node.input()) {
      if (in.empty()) {
        node.inputs.push_back(-1);
        continue;
      }
      const auto found = value_index.find(in);
      if (found == value_index.end()) {
        throw InputError(source, field, "input '" + in + "' is not produced by an earlier node, an initializer or a "
                                        "graph input (the graph must be topologically sorted)");
      }
      node.inputs.push_back(found->second);
      all_constant = all_constant && model->is_constant_[static_cast<size_t>(found->second)];
    }
    if (proto_node.output_size() == 0) throw InputError(source, field, "node has no outputs");
    for (const std::string& out : proto_node.output()) {
      if (value_index.count(out)) throw InputError(source, field, "output '" + out + "' is defined twice");
      node.outputs.push_back(new_value(out));
    }
    if (node.op == Op::kConstant) {
      if (!has_constant_value) throw InputError(source, field, "Constant without a value");
      const auto v = static_cast<size_t>(node.outputs[0]);
      model->constants_[v] = std::move(constant_value);
      model->is_constant_[v] = true;
    } else if (all_constant) {
      // Fold: shape arithmetic and constant subgraphs are evaluated once here, never per call.
      std::vector<const Tensor*> ins;
      for (int v : node.inputs) ins.push_back(v < 0 ? nullptr : &model->constants_[static_cast<size_t>(v)]);
      std::vector<Tensor> results(node.outputs.size());
      std::vector<Tensor*> outs;
      for (Tensor& t : results) outs.push_back(&t);
      EvalNode(source, model->opset_, node, ins, outs);
      for (size_t o = 0; o < node.outputs.size(); ++o) {
        const auto v = static_cast<size_t>(node.outputs[o]);
        model->constants_[v] = std::move(results[o]);
        model->is_constant_[v] = true;
      }
    } else {
      // A constant 2-D B of Gemm or MatMul is packed once here (packed_matrix.h).
      const bool gemm = node.op == Op::kGemm, matmul = node.op == Op::kMatMul;
      if ((gemm || matmul) && node.inputs.size() >= 2 && node.inputs[1] >= 0 &&
          model->is_constant_[static_cast<size_t>(node.inputs[1])]) {
        const Tensor& b = model->constants_[static_cast<size_t>(node.inputs[1])];
        if (b.type == Tensor::Type::kFloat && b.shape.size() == 2) {
          const std::int64_t rows = b.shape[0], cols = b.shape[1];
          node.packed_b = gemm && node.trans_b ? PackedMatrix(b.f.data(), cols, rows, 1, cols)
                                               : PackedMatrix(b.f.data(), rows, cols, cols, 1);
        }
      }
      model->nodes_.push_back(std::move(node));
    }
  }

  for (const auto& output : graph.output()) {
    const auto found = value_index.find(output.name());
    if (found == value_index.end()) {
      throw InputError(source, "output '" + output.name() + "'", "no node produces this graph output");
    }
    model->outputs_.push_back(ParseValueInfo(output, source, "output '" + output.name() + "'"));
    model->output_values_.push_back(found->second);
  }
  if (model->outputs_.empty()) throw InputError(source, "graph.output", "the graph has no outputs");

  // Trial run on zeros: shape errors surface now, with the node's name, rather than in the first episode.
  OnnxSession trial(model);
  for (size_t k = 0; k < model->inputs_.size(); ++k) {
    const std::vector<float> zeros(static_cast<size_t>(model->inputs_[k].numel()), 0.0f);
    trial.SetInput(static_cast<int>(k), zeros.data(), static_cast<std::int64_t>(zeros.size()));
  }
  trial.Run();
  for (size_t k = 0; k < model->outputs_.size(); ++k) {
    const Tensor& out = trial.output(static_cast<int>(k));
    const TensorInfo& declared = model->outputs_[k];
    if (out.type != Tensor::Type::kFloat) {
      throw InputError(source, "output '" + declared.name + "'", "computes an int64 tensor, not float32");
    }
    if (!declared.shape.empty() && out.numel() != declared.numel()) {
      throw InputError(source, "output '" + declared.name + "'",
                       "declared shape " + ShapeString(declared.shape) + " but the graph computes " +
                           ShapeString(out.shape));
    }
    model->output_shapes_.push_back(out.shape);
  }
  return model;
}

OnnxSession::OnnxSession(std::shared_ptr<const OnnxModel> model) : model_(std::move(model)) {
  LOCO_DEMAND(model_ != nullptr, "OnnxSession needs a model");
  values_.resize(model_->value_names_.size());
}

void OnnxSession::SetInput(int index, const float* values, std::int64_t count) {
  LOCO_DEMAND(index >= 0 && index < static_cast<int>(model_->inputs_.size()), "input index out of range");
  const TensorInfo& info = model_->inputs_[static_cast<size_t>(index)];
  if (count != info.numel()) {
    throw InputError(model_->source_, "input '" + info.name + "'",
                     "takes " + std::to_string(info.numel()) + " values " + ShapeString(info.shape) + ", got " +
                         std::to_string(count));
  }
  Tensor& t = values_[static_cast<size_t>(model_->input_values_[static_cast<size_t>(index)])];
  Shape shape = info.shape;
  for (std::int64_t& d : shape) d = d < 0 ? 1 : d;
  SetShape(&t, Tensor::Type::kFloat, shape);
  std::copy_n(values, count, t.f.begin());
}

void OnnxSession::Run() {
  const OnnxModel& m = *model_;
  std::vector<const Tensor*>& ins = scratch_inputs_;
  std::vector<Tensor*>& outs = scratch_outputs_;
  for (const OnnxModel::Node& node : m.nodes_) {
    ins.clear();
    outs.clear();
    for (int v : node.inputs) {
      if (v < 0) {
        ins.push_back(nullptr);
      } else {
        const auto idx = static_cast<size_t>(v);
        ins.push_back(m.is_constant_[idx] ? &m.constants_[idx] : &values_[idx]);
      }
    }
    for (int v : node.outputs) outs.push_back(&values_[static_cast<size_t>(v)]);
    EvalNode(m.source_, m.opset_, node, ins, outs);
  }
}

const Tensor& OnnxSession::output(int index) const {
  LOCO_DEMAND(index >= 0 && index < static_cast<int>(model_->outputs_.size()), "output index out of range");
  const auto v = static_cast<size_t>(model_->output_values_[static_cast<size_t>(index)]);
  return model_->is_constant_[v] ? model_->constants_[v] : values_[v];
}

const std::vector<float>& OnnxSession::Evaluate(const std::vector<float>& input, int output_index) {
  SetInput(0, input.data(), static_cast<std::int64_t>(input.size()));
  Run();
  return output(output_index).f;
}

}  // namespace locobench::policies::neural
