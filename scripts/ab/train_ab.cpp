// Driver for scripts/ab/run.sh: one density-MST training run (80 paper-like scenes of 300 features, spatial, the
// default 1500 evaluations, seed 1, one thread) by revision A and by revision B, alternated (each going first in turn),
// both density policies; prints the minimum and median CPU time of each, how often B was faster, and whether both
// visited the same search (same parameters, error, evaluations, iterations and runs). A is a revision before the
// training API was renamed (cairn::train), B one after (cairn::train_density_mst):
//   scripts/ab/run.sh b8ba666 HEAD scripts/ab/train_ab.cpp
// A = a revision before the training header was renamed (cluster/train.hpp), B = one after it.
#include <cairn_a/cluster/train.hpp>
#include <cairn_a/datasets/synthetic_scenes.hpp>
#include <cairn_b/cluster/density_mst_training.hpp>
#include <cairn_b/datasets/synthetic_scenes.hpp>
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <vector>

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Process CPU time of f() in seconds: on a shared machine it drifts far less than wall time (one thread).
template <class F>
double seconds(F&& f) {
  const double t = cpu_now();
  f();
  return cpu_now() - t;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

template <class P, class Q>
bool same(const P& a, const Q& b) {
  return a.C1 == b.C1 && a.K1 == b.K1 && a.L1 == b.L1 && a.C2 == b.C2 && a.K2 == b.K2 && a.L2 == b.L2 &&
         a.min_members == b.min_members && a.passes == b.passes;
}

int main() {
  cairn_a::SceneOptions oa;
  oa.spatial = true;
  cairn_b::SceneOptions ob;
  ob.spatial = true;
  const auto scenes_a = cairn_a::generate_scenes(cairn_a::ObjectCatalogue::paper_like(), 80, oa, 1001);
  const auto scenes_b = cairn_b::generate_scenes(cairn_b::ObjectCatalogue::paper_like(), 80, ob, 1001);
  const int trials = 15;
  for (const int d : {0, 1}) {
    const auto ka = d == 0 ? cairn_a::DensityKind::inverse_sum : cairn_a::DensityKind::sum_inverse;
    const auto kb = d == 0 ? cairn_b::DensityKind::inverse_sum : cairn_b::DensityKind::sum_inverse;
    const auto ta = cairn_a::make_training_scenes(scenes_a, ka);
    const auto tb = cairn_b::make_density_mst_training_scenes(scenes_b, kb);
    cairn_a::TrainingOptions pa;
    pa.seed = 1;
    pa.threads = cairn_a::Threads{1};
    cairn_b::DensityMstTrainingOptions pb;
    pb.seed = 1;
    pb.threads = cairn_b::Threads{1};
    std::vector<double> sa, sb;
    int b_faster = 0;
    bool identical = true;
    for (int t = 0; t < trials; ++t) {
      cairn_a::TrainingResult ra;
      cairn_b::DensityMstTrainingResult rb;
      double a = 0.0, b = 0.0;
      if (t % 2 == 0) {  // alternate which goes first
        a = seconds([&] { ra = cairn_a::train(ta, pa); });
        b = seconds([&] { rb = cairn_b::train_density_mst(tb, pb); });
      } else {
        b = seconds([&] { rb = cairn_b::train_density_mst(tb, pb); });
        a = seconds([&] { ra = cairn_a::train(ta, pa); });
      }
      sa.push_back(a);
      sb.push_back(b);
      b_faster += b < a;
      identical = identical && same(ra.parameters, rb.parameters) && ra.training_error == rb.training_error &&
                  ra.evaluations == rb.evaluations && ra.iterations == rb.iterations && ra.restarts == rb.restarts &&
                  ra.training.clusters_found == rb.training.clusters_found;
      if (t == 0) {
        std::printf("%s: error A %.6f B %.6f, evaluations A %zu B %zu, iterations A %zu B %zu, runs A %zu B %zu\n",
                    cairn_b::to_string(kb), ra.training_error, rb.training_error, ra.evaluations, rb.evaluations,
                    ra.iterations, rb.iterations, ra.restarts, rb.restarts);
      }
    }
    std::printf(
        "%s: A min %.1f median %.1f ms, B min %.1f median %.1f ms, B/A min %.3f median %.3f, B faster %d/%d, "
        "identical search %s\n",
        cairn_b::to_string(kb), 1e3 * *std::min_element(sa.begin(), sa.end()), 1e3 * median(sa),
        1e3 * *std::min_element(sb.begin(), sb.end()), 1e3 * median(sb),
        *std::min_element(sb.begin(), sb.end()) / *std::min_element(sa.begin(), sa.end()), median(sb) / median(sa),
        b_faster, trials, identical ? "yes" : "NO");
  }
}
