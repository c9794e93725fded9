#include <cosk/graph/run_family_mpi.h>

#include <cosk/core/errors.h>
#include <cosk/graph/run_family_pipeline.h>
#include <cosk/pipeline/pipeline_steps.h>
#include <cosk/pipeline/run_family_sequential.h>

#ifdef COSK_HAVE_MPI
#include <mpi.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstring>
#include <map>
#include <numeric>
#include <optional>
#endif

namespace cosk {

#ifndef COSK_HAVE_MPI

bool cosk_has_mpi() { return false; }

MpiSession::MpiSession() { throw InvalidInput("cosk was built without MPI (install libopenmpi-dev and reconfigure)"); }
MpiSession::~MpiSession() = default;

MpiFamilyResult run_family_mpi(const std::vector<std::filesystem::path>&, const PipelineParams&,
                               const GraphOptions&) {
  throw InvalidInput("cosk was built without MPI (install libopenmpi-dev and reconfigure)");
}

std::string gather_family_json(const std::string&) {
  throw InvalidInput("cosk was built without MPI");
}

#else

bool cosk_has_mpi() { return true; }

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_SERIALIZED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

namespace {

// A flat byte buffer with typed appends and reads, for MPI messages.
class Buffer {
 public:
  template <class T>
  void put(const T& value) {
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.insert(bytes_.end(), p, p + sizeof(T));
  }
  void put_bytes(const void* data, size_t size) {
    const auto* p = static_cast<const char*>(data);
    bytes_.insert(bytes_.end(), p, p + size);
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    put_bytes(s.data(), s.size());
  }
  std::vector<char>& bytes() { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class Reader {
 public:
  Reader(const char* data, size_t size) : data_(data), size_(size) {}
  template <class T>
  T get() {
    T value;
    take(&value, sizeof(T));
    return value;
  }
  void take(void* out, size_t size) {
    if (offset_ + size > size_) throw SolverError("MPI: truncated message");
    if (size == 0) return;  // (an empty Eigen vector's data() may be null)
    std::memcpy(out, data_ + offset_, size);
    offset_ += size;
  }
  std::string get_string() {
    std::string s(get<std::uint64_t>(), '\0');
    take(s.data(), s.size());
    return s;
  }
  bool done() const { return offset_ == size_; }

 private:
  const char* data_;
  size_t size_;
  size_t offset_ = 0;
};

void put_histograms(Buffer& b, const EdgeHistograms& h) {
  b.put<int>(h.bins);
  b.put<std::int64_t>(h.H.rows());
  b.put<std::int64_t>(h.H.cols());
  b.put_bytes(h.H.data(), sizeof(double) * static_cast<size_t>(h.H.size()));
  b.put<std::int64_t>(static_cast<std::int64_t>(h.empty.size()));
  for (bool e : h.empty) b.put<char>(e ? 1 : 0);
  b.put<std::int64_t>(h.tip_distance.size());
  b.put_bytes(h.tip_distance.data(), sizeof(double) * static_cast<size_t>(h.tip_distance.size()));
  b.put<int>(h.skeleton_cycles);
}

EdgeHistograms get_histograms(Reader& r) {
  EdgeHistograms h;
  h.bins = r.get<int>();
  const auto rows = r.get<std::int64_t>(), cols = r.get<std::int64_t>();
  h.H.resize(rows, cols);
  r.take(h.H.data(), sizeof(double) * static_cast<size_t>(h.H.size()));
  h.empty.resize(static_cast<size_t>(r.get<std::int64_t>()));
  for (size_t i = 0; i < h.empty.size(); ++i) h.empty[i] = r.get<char>() != 0;
  h.tip_distance.resize(r.get<std::int64_t>());
  r.take(h.tip_distance.data(), sizeof(double) * static_cast<size_t>(h.tip_distance.size()));
  h.skeleton_cycles = r.get<int>();
  return h;
}

// Gathers variable-size byte buffers on rank 0.
std::vector<std::vector<char>> gather_bytes(const std::vector<char>& mine, int rank, int ranks) {
  int size = static_cast<int>(mine.size());
  std::vector<int> sizes(static_cast<size_t>(ranks));
  MPI_Gather(&size, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(static_cast<size_t>(ranks), 0);
  std::vector<char> all;
  if (rank == 0) {
    std::partial_sum(sizes.begin(), sizes.end() - 1, offsets.begin() + 1);
    all.resize(static_cast<size_t>(offsets.back() + sizes.back()));
  }
  MPI_Gatherv(mine.data(), size, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0,
              MPI_COMM_WORLD);
  std::vector<std::vector<char>> parts;
  if (rank == 0)
    for (int r = 0; r < ranks; ++r)
      parts.emplace_back(all.begin() + offsets[static_cast<size_t>(r)],
                         all.begin() + offsets[static_cast<size_t>(r)] + sizes[static_cast<size_t>(r)]);
  return parts;
}

// Scatters one byte buffer per rank from rank 0.
std::vector<char> scatter_bytes(const std::vector<std::vector<char>>& parts, int rank, int ranks) {
  std::vector<int> sizes(static_cast<size_t>(ranks), 0), offsets(static_cast<size_t>(ranks), 0);
  std::vector<char> all;
  if (rank == 0) {
    for (int r = 0; r < ranks; ++r) sizes[static_cast<size_t>(r)] = static_cast<int>(parts[static_cast<size_t>(r)].size());
    std::partial_sum(sizes.begin(), sizes.end() - 1, offsets.begin() + 1);
    for (const auto& p : parts) all.insert(all.end(), p.begin(), p.end());
  }
  int size = 0;
  MPI_Scatter(sizes.data(), 1, MPI_INT, &size, 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<char> mine(static_cast<size_t>(size));
  MPI_Scatterv(all.data(), sizes.data(), offsets.data(), MPI_CHAR, mine.data(), size, MPI_CHAR, 0,
               MPI_COMM_WORLD);
  return mine;
}

// The family barrier across ranks: this rank's shapes in, the family clustering (with this
// rank's edge labels) out. Collective.
FamilyClustering distributed_cluster(
    const std::vector<std::string>& names, const std::vector<EdgeHistograms>& histograms,
    const std::function<FamilyClustering(const std::vector<std::string>&, const std::vector<EdgeHistograms>&)>& cluster,
    int rank, int ranks, FamilyClustering& whole_family) {
  Buffer out;
  out.put<std::int64_t>(static_cast<std::int64_t>(names.size()));
  for (size_t i = 0; i < names.size(); ++i) {
    out.put_string(names[i]);
    put_histograms(out, histograms[i]);
  }
  const auto gathered = gather_bytes(out.bytes(), rank, ranks);

  std::vector<std::vector<char>> replies(static_cast<size_t>(ranks));
  if (rank == 0) {
    // Every shape that reached the barrier on any rank, in name order (= ShapeId order).
    std::map<std::string, std::pair<int, EdgeHistograms>> family;
    std::vector<std::vector<std::string>> names_of_rank(static_cast<size_t>(ranks));
    for (int r = 0; r < ranks; ++r) {
      Reader in(gathered[static_cast<size_t>(r)].data(), gathered[static_cast<size_t>(r)].size());
      const auto count = in.get<std::int64_t>();
      for (std::int64_t i = 0; i < count; ++i) {
        std::string name = in.get_string();
        names_of_rank[static_cast<size_t>(r)].push_back(name);
        family.emplace(std::move(name), std::make_pair(r, get_histograms(in)));
      }
    }
    std::vector<std::string> all_names;
    std::vector<EdgeHistograms> all;
    for (auto& [name, entry] : family) {
      all_names.push_back(name);
      all.push_back(std::move(entry.second));
    }
    std::string error;
    FamilyClustering clustering;
    try {
      if (!all.empty()) clustering = cluster(all_names, all);
    } catch (const std::exception& e) {
      error = e.what();
    }
    std::map<std::string, size_t> id;
    for (size_t i = 0; i < all_names.size(); ++i) id[all_names[i]] = i;
    for (int r = 0; r < ranks; ++r) {
      Buffer reply;
      reply.put_string(error);
      for (double a : clustering.alpha) reply.put<double>(a);
      reply.put<int>(clustering.parts);
      reply.put<int>(clustering.iterations);
      reply.put<char>(clustering.parts_suggested ? 1 : 0);
      reply.put<char>(clustering.tip_covariate ? 1 : 0);
      reply.put<std::int64_t>(static_cast<std::int64_t>(names_of_rank[static_cast<size_t>(r)].size()));
      for (const std::string& name : names_of_rank[static_cast<size_t>(r)]) {
        const Eigen::VectorXi& labels = error.empty() ? clustering.edge_labels[id[name]] : Eigen::VectorXi();
        reply.put<std::int64_t>(labels.size());
        reply.put_bytes(labels.data(), sizeof(int) * static_cast<size_t>(labels.size()));
      }
      replies[static_cast<size_t>(r)] = std::move(reply.bytes());
    }
    if (error.empty()) whole_family = std::move(clustering);
  }
  const std::vector<char> mine = scatter_bytes(replies, rank, ranks);
  Reader in(mine.data(), mine.size());
  const std::string error = in.get_string();
  if (!error.empty()) throw SolverError("family clustering failed on rank 0: " + error);
  FamilyClustering clustering;
  for (double& a : clustering.alpha) a = in.get<double>();
  clustering.parts = in.get<int>();
  clustering.iterations = in.get<int>();
  clustering.parts_suggested = in.get<char>() != 0;
  clustering.tip_covariate = in.get<char>() != 0;
  const auto count = in.get<std::int64_t>();
  for (std::int64_t i = 0; i < count; ++i) {
    Eigen::VectorXi labels(in.get<std::int64_t>());
    in.take(labels.data(), sizeof(int) * static_cast<size_t>(labels.size()));
    clustering.edge_labels.push_back(std::move(labels));
  }
  return clustering;
}

}  // namespace

MpiFamilyResult run_family_mpi(const std::vector<std::filesystem::path>& meshes,
                               const PipelineParams& params, const GraphOptions& options) {
  MpiFamilyResult out;
  MPI_Comm_rank(MPI_COMM_WORLD, &out.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &out.ranks);
  const auto ordered = order_by_shape_name(meshes);
  std::vector<std::filesystem::path> mine;
  for (size_t i = 0; i < ordered.size(); ++i)
    if (static_cast<int>(i % static_cast<size_t>(out.ranks)) == out.rank) mine.push_back(ordered[i]);

  PipelineSteps steps = default_pipeline_steps(params);
  const auto cluster = steps.cluster;
  bool joined = false;
  std::optional<FamilyClustering> family;
  steps.cluster = [&](const std::vector<std::string>& names, const std::vector<EdgeHistograms>& histograms) {
    joined = true;
    family = distributed_cluster(names, histograms, cluster, out.rank, out.ranks, out.family_clustering);
    return *family;
  };
  out.local = run_family_pipeline(mine, params, steps, options);
  // A rank none of whose shapes reached the barrier still takes part in the collective.
  if (!joined) family = distributed_cluster({}, {}, cluster, out.rank, out.ranks, out.family_clustering);
  out.local.clustering.alpha = family->alpha;
  out.local.clustering.parts = family->parts;
  out.local.clustering.iterations = family->iterations;
  out.local.clustering.parts_suggested = family->parts_suggested;
  out.local.clustering.tip_covariate = family->tip_covariate;
  out.local.expected_shapes = static_cast<int>(ordered.size());
  int failures = static_cast<int>(out.local.failures.size());
  MPI_Allreduce(&failures, &out.total_failures, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  return out;
}

std::string gather_family_json(const std::string& local_json) {
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const std::vector<char> mine(local_json.begin(), local_json.end());
  const auto parts = gather_bytes(mine, rank, ranks);
  if (rank != 0) return {};
  nlohmann::json merged = nlohmann::json::parse(std::string(parts[0].begin(), parts[0].end()));
  auto by_name = [](const nlohmann::json& a, const nlohmann::json& b) {
    return a.at("name").get<std::string>() < b.at("name").get<std::string>();
  };
  std::vector<nlohmann::json> shapes, failures;
  nlohmann::json timings = nlohmann::json::object();
  nlohmann::json cache_counts = nlohmann::json::object();
  for (const auto& part : parts) {
    const nlohmann::json j = nlohmann::json::parse(std::string(part.begin(), part.end()));
    for (const auto& s : j.at("shapes")) shapes.push_back(s);
    for (const auto& f : j.at("failures")) failures.push_back(f);
    for (const auto& [stage, seconds] : j.at("timings").items())
      timings[stage] = timings.value(stage, 0.0) + seconds.get<double>();
    if (j.contains("cache"))  // summed over the ranks, like the timings
      for (const char* count : {"hits", "write_failures"})
        cache_counts[count] = cache_counts.value(count, 0) + j["cache"][count].get<int>();
  }
  if (merged.contains("cache")) merged["cache"].update(cache_counts);
  std::sort(shapes.begin(), shapes.end(), by_name);
  std::sort(failures.begin(), failures.end(), by_name);
  merged["shapes"] = shapes;
  merged["failures"] = failures;
  merged["timings"] = timings;
  merged["ranks"] = ranks;
  return merged.dump(2) + "\n";
}

#endif

}  // namespace cosk
