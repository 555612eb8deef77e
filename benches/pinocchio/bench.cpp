// Pinocchio side of the symdyn benchmarks (issue 7, "Against Pinocchio").
//
// Reads robot files written by harness.py (the chain as Pinocchio sees it,
// converted from robots/*.toml, plus reference cases from the Robotics
// Toolbox fixtures and ERRATA), checks Pinocchio against every reference
// value and its forward dynamics and derivatives against identities and
// finite differences, and times the algorithms of a control loop on seeded
// random states.
//
// Output, one record per line, parsed by harness.py:
//   check <robot> <source> <quantity> <max |difference|> <tolerance> <cases> <ok|FAIL>
//   time <robot> <quantity> <median ns/call> <min> <max> <wall-clock median> <calls per repetition>
// (ns/call of thread CPU time unless said otherwise).
// A robot with a failed check is not timed (timing a different robot is
// worthless) and the exit status is 1.

#include <pinocchio/multibody.hpp>

#include <pinocchio/algorithm/aba-derivatives.hpp>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/frames.hpp>
#include <pinocchio/algorithm/jacobian.hpp>
#include <pinocchio/algorithm/kinematics.hpp>
#include <pinocchio/algorithm/rnea-derivatives.hpp>
#include <pinocchio/algorithm/rnea.hpp>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
  using pinocchio::Data;
  using pinocchio::Model;
  using pinocchio::SE3;
  using Eigen::MatrixXd;
  using Eigen::VectorXd;
  using Matrix6x = Eigen::Matrix<double, 6, Eigen::Dynamic>;

  // Makes the compiler assume `p` is read and memory is clobbered, so the
  // result of a timed call cannot be optimised away (google-benchmark's trick).
  inline void escape(const void * p)
  {
    asm volatile("" : : "g"(p) : "memory");
  }

  struct Case
  {
    std::string source;
    double tolerance = 0.0;
    VectorXd q, qd, qdd;
    std::map<std::string, VectorXd> expected; // quantity -> values, matrices row-major
  };

  struct Robot
  {
    std::string name;
    Model model;
    pinocchio::FrameIndex ee = 0;
    std::vector<bool> prismatic;
    std::vector<Case> cases;
  };

  class Reader
  {
  public:
    explicit Reader(const std::string & path)
    : path_(path)
    , in_(path)
    {
      if (!in_)
        throw std::runtime_error(path + ": cannot open");
    }

    std::string word()
    {
      std::string w;
      if (!(in_ >> w))
        throw std::runtime_error(path_ + ": unexpected end of file");
      return w;
    }

    void expect(const std::string & keyword)
    {
      const std::string w = word();
      if (w != keyword)
        throw std::runtime_error(path_ + ": expected '" + keyword + "', found '" + w + "'");
    }

    double number()
    {
      const std::string w = word();
      try
      {
        std::size_t used = 0;
        const double x = std::stod(w, &used);
        if (used == w.size())
          return x;
      }
      catch (const std::exception &)
      {
      }
      throw std::runtime_error(path_ + ": expected a number, found '" + w + "'");
    }

    VectorXd numbers(Eigen::Index n)
    {
      VectorXd v(n);
      for (Eigen::Index k = 0; k < n; ++k)
        v[k] = number();
      return v;
    }

    // 12 numbers: rotation row-major, then translation.
    SE3 placement()
    {
      Eigen::Matrix3d rotation;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          rotation(r, c) = number();
      const Eigen::Vector3d translation = numbers(3);
      return SE3(rotation, translation);
    }

  private:
    std::string path_;
    std::ifstream in_;
  };

  Eigen::Index expected_size(const std::string & quantity, Eigen::Index n)
  {
    if (quantity == "M" || quantity == "C")
      return n * n;
    if (quantity == "fkine")
      return 16;
    if (quantity == "jacob0")
      return 6 * n;
    if (quantity == "tau" || quantity == "g" || quantity == "nle" || quantity == "Cqd")
      return n;
    throw std::runtime_error("unknown reference quantity '" + quantity + "'");
  }

  Robot read_robot(const std::string & path)
  {
    Reader in(path);
    Robot robot;
    in.expect("robot");
    robot.name = in.word();
    in.expect("dof");
    const int dof = static_cast<int>(in.number());
    in.expect("gravity");
    robot.model.gravity.linear(in.numbers(3));

    pinocchio::JointIndex parent = 0;
    std::vector<double> armature;
    for (int i = 0; i < dof; ++i)
    {
      in.expect("joint");
      const std::string name = in.word();
      const std::string kind = in.word();
      const SE3 placement = in.placement();
      const double mass = in.number();
      const Eigen::Vector3d com = in.numbers(3);
      Eigen::Matrix3d inertia;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
          inertia(r, c) = in.number();
      const SE3 body = in.placement();
      armature.push_back(in.number());
      if (kind == "R")
        parent = robot.model.addJoint(parent, pinocchio::JointModelRZ(), placement, name);
      else if (kind == "P")
        parent = robot.model.addJoint(parent, pinocchio::JointModelPZ(), placement, name);
      else
        throw std::runtime_error(path + ": joint " + name + ": kind must be R or P");
      robot.prismatic.push_back(kind == "P");
      robot.model.appendBodyToJoint(
        parent, pinocchio::Inertia(mass, com, pinocchio::Symmetric3(inertia)), body);
    }
    for (int i = 0; i < dof; ++i)
      robot.model.armature[i] = armature[static_cast<std::size_t>(i)];
    in.expect("ee");
    robot.ee = robot.model.addFrame(
      pinocchio::Frame("ee", parent, in.placement(), pinocchio::FrameType::OP_FRAME));

    for (std::string w = in.word(); w != "endrobot"; w = in.word())
    {
      if (w != "case")
        throw std::runtime_error(path + ": expected 'case' or 'endrobot', found '" + w + "'");
      Case c;
      c.source = in.word();
      c.tolerance = in.number();
      in.expect("q");
      c.q = in.numbers(dof);
      in.expect("qd");
      c.qd = in.numbers(dof);
      in.expect("qdd");
      c.qdd = in.numbers(dof);
      for (std::string key = in.word(); key != "end"; key = in.word())
        c.expected[key] = in.numbers(expected_size(key, dof));
      robot.cases.push_back(std::move(c));
    }
    return robot;
  }

  // Every quantity the harness compares, computed by Pinocchio at one state,
  // in the references' layout (matrices row-major).
  std::map<std::string, VectorXd>
  evaluate(const Robot & robot, Data & data, const VectorXd & q, const VectorXd & qd, const VectorXd & qdd)
  {
    const Model & model = robot.model;
    const Eigen::Index n = model.nv;
    std::map<std::string, VectorXd> out;
    auto row_major = [](const MatrixXd & m) {
      const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> r = m;
      return VectorXd(Eigen::Map<const VectorXd>(r.data(), r.size()));
    };

    out["tau"] = pinocchio::rnea(model, data, q, qd, qdd);

    pinocchio::crba(model, data, q);
    MatrixXd m = data.M;
    m.triangularView<Eigen::StrictlyLower>() = m.transpose().triangularView<Eigen::StrictlyLower>();
    out["M"] = row_major(m);

    out["g"] = pinocchio::computeGeneralizedGravity(model, data, q);
    out["nle"] = pinocchio::nonLinearEffects(model, data, q, qd);
    const MatrixXd c = pinocchio::computeCoriolisMatrix(model, data, q, qd);
    out["C"] = row_major(c);
    out["Cqd"] = c * qd;

    pinocchio::forwardKinematics(model, data, q);
    pinocchio::updateFramePlacement(model, data, robot.ee);
    out["fkine"] = row_major(data.oMf[robot.ee].toHomogeneousMatrix());

    Matrix6x jacobian = Matrix6x::Zero(6, n);
    pinocchio::computeFrameJacobian(
      model, data, q, robot.ee, pinocchio::LOCAL_WORLD_ALIGNED, jacobian);
    out["jacob0"] = row_major(jacobian);

    // The identities that tie the timed functions together: a wrong C matrix
    // or nle would not show in the reference comparison otherwise.
    out["identity:rnea=M*qdd+nle"] = out["tau"] - (m * qdd + out["nle"]);
    out["identity:C*qd=nle-g"] = out["Cqd"] - (out["nle"] - out["g"]);

    // Forward dynamics inverts inverse dynamics; M⁻¹ inverts M.
    const VectorXd tau = out["tau"];
    out["identity:aba(rnea)=qdd"] = VectorXd(pinocchio::aba(model, data, q, qd, tau)) - qdd;
    pinocchio::computeMinverse(model, data, q);
    MatrixXd minv = data.Minv;
    minv.triangularView<Eigen::StrictlyLower>() = minv.transpose().triangularView<Eigen::StrictlyLower>();
    out["identity:Minv*M=I"] = row_major(minv * m - MatrixXd::Identity(n, n));

    // The analytical derivatives against central differences (step h).
    const double h = 1e-5;
    pinocchio::computeRNEADerivatives(model, data, q, qd, qdd);
    const MatrixXd dtau_dq = data.dtau_dq, dtau_dv = data.dtau_dv;
    pinocchio::computeABADerivatives(model, data, q, qd, tau);
    const MatrixXd ddq_dq = data.ddq_dq, ddq_dv = data.ddq_dv;
    // rnea and aba return a reference into `data`: copy each side first.
    auto tau_of = [&](const VectorXd & qq, const VectorXd & vv) { return VectorXd(pinocchio::rnea(model, data, qq, vv, qdd)); };
    auto ddq_of = [&](const VectorXd & qq, const VectorXd & vv) { return VectorXd(pinocchio::aba(model, data, qq, vv, tau)); };
    MatrixXd fd_tau_q(n, n), fd_tau_v(n, n), fd_ddq_q(n, n), fd_ddq_v(n, n);
    for (Eigen::Index j = 0; j < n; ++j)
    {
      VectorXd e = VectorXd::Zero(n);
      e[j] = h;
      fd_tau_q.col(j) = (tau_of(q + e, qd) - tau_of(q - e, qd)) / (2 * h);
      fd_tau_v.col(j) = (tau_of(q, qd + e) - tau_of(q, qd - e)) / (2 * h);
      fd_ddq_q.col(j) = (ddq_of(q + e, qd) - ddq_of(q - e, qd)) / (2 * h);
      fd_ddq_v.col(j) = (ddq_of(q, qd + e) - ddq_of(q, qd - e)) / (2 * h);
    }
    // Relative to the size of the derivative (central differences lose
    // digits in proportion to it).
    auto relative = [&](const MatrixXd & analytic, const MatrixXd & numeric) {
      return VectorXd(row_major(analytic - numeric) / std::max(1.0, numeric.cwiseAbs().maxCoeff()));
    };
    out["finite-difference:dtau/dq"] = relative(dtau_dq, fd_tau_q);
    out["finite-difference:dtau/dv"] = relative(dtau_dv, fd_tau_v);
    out["finite-difference:dddq/dq"] = relative(ddq_dq, fd_ddq_q);
    out["finite-difference:dddq/dv"] = relative(ddq_dv, fd_ddq_v);
    return out;
  }

  // max |v_i|, +inf when any entry is NaN or infinite (std::max and
  // maxCoeff would let a NaN through).
  double max_abs(const VectorXd & v)
  {
    return v.allFinite() ? v.cwiseAbs().maxCoeff() : std::numeric_limits<double>::infinity();
  }

  struct CheckResult
  {
    double max_diff = 0.0;
    double tolerance = 0.0;
    int cases = 0;
  };

  // Compares Pinocchio with every reference case and the identities on the
  // timing states; prints one line per (source, quantity); true when all pass.
  bool check(const Robot & robot, const std::vector<VectorXd> & qs, const std::vector<VectorXd> & qds,
             const std::vector<VectorXd> & qdds, double identity_tolerance, double difference_tolerance)
  {
    Data data(robot.model);
    std::map<std::pair<std::string, std::string>, CheckResult> results;
    for (const Case & c : robot.cases)
    {
      const auto got = evaluate(robot, data, c.q, c.qd, c.qdd);
      for (const auto & [quantity, expected] : c.expected)
      {
        CheckResult & r = results[{c.source, quantity}];
        r.max_diff = std::max(r.max_diff, max_abs(got.at(quantity) - expected));
        r.tolerance = c.tolerance;
        ++r.cases;
      }
    }
    for (std::size_t k = 0; k < qs.size(); ++k)
    {
      const auto got = evaluate(robot, data, qs[k], qds[k], qdds[k]);
      for (const auto & [quantity, residual] : got)
      {
        const bool identity = quantity.rfind("identity:", 0) == 0;
        const bool difference = quantity.rfind("finite-difference:", 0) == 0;
        if (!identity && !difference)
          continue;
        CheckResult & r =
          results[{"random-states", quantity.substr(quantity.find(':') + 1)}];
        r.max_diff = std::max(r.max_diff, max_abs(residual));
        r.tolerance = identity ? identity_tolerance : difference_tolerance;
        ++r.cases;
      }
    }
    bool ok = true;
    for (const auto & [key, r] : results)
    {
      const bool pass = r.max_diff <= r.tolerance;
      ok = ok && pass;
      std::printf(
        "check %s %s %s %.3e %.1e %d %s\n", robot.name.c_str(), key.first.c_str(), key.second.c_str(),
        r.max_diff, r.tolerance, r.cases, pass ? "ok" : "FAIL");
    }
    return ok;
  }

  struct Timing
  {
    double median, min, max; // thread CPU time, ns/call
    double wall_median;      // wall-clock time, ns/call
    std::size_t calls;
  };

  // Time this thread has run, in ns: unlike the wall clock it does not count
  // the time the scheduler gives to the other engineers' jobs on a shared
  // machine.
  inline double thread_cpu_ns()
  {
    timespec t;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
  }

  inline double wall_ns()
  {
    using namespace std::chrono;
    return duration<double, std::nano>(steady_clock::now().time_since_epoch()).count();
  }

  double median(std::vector<double> v)
  {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }

  // ns/call of `f(k)`, k cycling over the pre-generated states: calibrated to
  // ~10 ms of CPU time per repetition, median of `repetitions`.
  template<typename F>
  Timing time_ns(F && f, std::size_t states, int repetitions)
  {
    if (states == 0 || (states & (states - 1)) != 0)
      throw std::invalid_argument("the number of states must be a power of two");
    const std::size_t mask = states - 1; // i & mask: no division in the loop
    auto run = [&](std::size_t calls) {
      const double cpu = thread_cpu_ns(), wall = wall_ns();
      for (std::size_t i = 0; i < calls; ++i)
        f(i & mask);
      return std::pair{thread_cpu_ns() - cpu, wall_ns() - wall};
    };
    std::size_t calls = 256;
    double elapsed = run(calls).first;
    while (elapsed < 2e6)
    {
      calls *= 2;
      elapsed = run(calls).first;
    }
    calls = static_cast<std::size_t>(static_cast<double>(calls) * 1e7 / elapsed) + 1;
    std::vector<double> cpu, wall;
    for (int r = 0; r < repetitions; ++r)
    {
      const auto [c, w] = run(calls);
      cpu.push_back(c / static_cast<double>(calls));
      wall.push_back(w / static_cast<double>(calls));
    }
    return {median(cpu), *std::min_element(cpu.begin(), cpu.end()), *std::max_element(cpu.begin(), cpu.end()),
            median(wall), calls};
  }

  void time_robot(const Robot & robot, const std::vector<VectorXd> & qs, const std::vector<VectorXd> & qds,
                  const std::vector<VectorXd> & qdds, int repetitions)
  {
    const Model & model = robot.model;
    Data data(model);
    Matrix6x jacobian = Matrix6x::Zero(6, model.nv);
    const std::size_t states = qs.size();
    const pinocchio::FrameIndex ee = robot.ee;

    // A generic lambda, not std::function: each timed body is inlined into
    // its own loop with no indirect call.
    auto measure = [&](const char * quantity, auto && f) {
      const Timing t = time_ns(f, states, repetitions);
      std::printf(
        "time %s %s %.1f %.1f %.1f %.1f %zu\n", robot.name.c_str(), quantity, t.median, t.min, t.max,
        t.wall_median, t.calls);
      std::fflush(stdout);
    };
    measure("rnea", [&](std::size_t k) {
      pinocchio::rnea(model, data, qs[k], qds[k], qdds[k]);
      escape(data.tau.data());
    });
    measure("crba", [&](std::size_t k) {
      pinocchio::crba(model, data, qs[k]);
      escape(data.M.data());
    });
    measure("gravity", [&](std::size_t k) {
      pinocchio::computeGeneralizedGravity(model, data, qs[k]);
      escape(data.g.data());
    });
    measure("coriolis", [&](std::size_t k) {
      pinocchio::computeCoriolisMatrix(model, data, qs[k], qds[k]);
      escape(data.C.data());
    });
    measure("nle", [&](std::size_t k) {
      pinocchio::nonLinearEffects(model, data, qs[k], qds[k]);
      escape(data.nle.data());
    });
    measure("fkine", [&](std::size_t k) {
      pinocchio::forwardKinematics(model, data, qs[k]);
      pinocchio::updateFramePlacement(model, data, ee);
      escape(&data.oMf[ee]);
    });
    measure("jacobian", [&](std::size_t k) {
      pinocchio::computeFrameJacobian(model, data, qs[k], ee, pinocchio::LOCAL_WORLD_ALIGNED, jacobian);
      escape(jacobian.data());
    });
    // Forward dynamics from the torques rnea gives at the state, so q̈ is
    // the state's (any τ would do; these are bounded).
    std::vector<VectorXd> taus;
    for (std::size_t k = 0; k < states; ++k)
      taus.push_back(pinocchio::rnea(model, data, qs[k], qds[k], qdds[k]));
    measure("aba", [&](std::size_t k) {
      pinocchio::aba(model, data, qs[k], qds[k], taus[k]);
      escape(data.ddq.data());
    });
    measure("minverse", [&](std::size_t k) {
      pinocchio::computeMinverse(model, data, qs[k]);
      escape(data.Minv.data());
    });
    measure("rnea_derivatives", [&](std::size_t k) {
      pinocchio::computeRNEADerivatives(model, data, qs[k], qds[k], qdds[k]);
      escape(data.dtau_dq.data());
      escape(data.dtau_dv.data());
      escape(data.M.data());
    });
    measure("aba_derivatives", [&](std::size_t k) {
      pinocchio::computeABADerivatives(model, data, qs[k], qds[k], taus[k]);
      escape(data.ddq_dq.data());
      escape(data.ddq_dv.data());
      escape(data.Minv.data());
    });
  }
} // namespace

int main(int argc, char ** argv)
{
  // usage: bench [--check-only] [--repetitions N] robot-file...
  bool check_only = false;
  int repetitions = 15;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--check-only")
      check_only = true;
    else if (arg == "--repetitions" && i + 1 < argc)
      repetitions = std::max(1, std::atoi(argv[++i]));
    else
      files.push_back(arg);
  }
  if (files.empty())
  {
    std::fprintf(stderr, "usage: %s [--check-only] [--repetitions N] robot-file...\n", argv[0]);
    return 2;
  }

  bool all_ok = true;
  for (const std::string & file : files)
  {
    Robot robot;
    try
    {
      robot = read_robot(file);
    }
    catch (const std::exception & e)
    {
      std::fprintf(stderr, "error: %s\n", e.what());
      return 2;
    }

    // Seeded random states, the same on every run: q in [-pi, pi] for a
    // revolute joint and [-0.5, 0.5] m for a prismatic one, qd, qdd in [-2, 2].
    constexpr std::size_t states = 256;
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    std::vector<VectorXd> qs, qds, qdds;
    const Eigen::Index n = robot.model.nv;
    for (std::size_t k = 0; k < states; ++k)
    {
      VectorXd q(n), qd(n), qdd(n);
      for (Eigen::Index i = 0; i < n; ++i)
      {
        q[i] = unit(rng) * (robot.prismatic[static_cast<std::size_t>(i)] ? 0.5 : EIGEN_PI);
        qd[i] = 2.0 * unit(rng);
        qdd[i] = 2.0 * unit(rng);
      }
      qs.push_back(q);
      qds.push_back(qd);
      qdds.push_back(qdd);
    }

    // Central differences with h = 1e-5: truncation ~h² and rounding
    // ~1e-16/h, relative, well below 1e-6.
    const bool ok = check(robot, qs, qds, qdds, 1e-9, 1e-6);
    all_ok = all_ok && ok;
    if (!ok)
      std::printf("# %s FAILED its checks: not timed\n", robot.name.c_str());
    else if (!check_only)
      time_robot(robot, qs, qds, qdds, repetitions);
    std::fflush(stdout);
  }
  return all_ok ? 0 : 1;
}
