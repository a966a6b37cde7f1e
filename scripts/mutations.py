"""The mutations scripts/mutate.py applies, one at a time.

Each entry: id, file (relative to the repository root), what (one line),
find (exact text; must occur exactly once in the file), replace -- or, for
one bug made in several places, edits: [(file, find, replace), ...] -- and tests:
(test executable, gtest filter) pairs -- the executables are the ninja
targets rebuilt, the filter picks the relevant tests. Plausible bugs only:
a wrong sign, exponent, factor, a dropped term, swapped indices, the
thesis's misprints.
"""

SPECTRUM = [("spectrum_test", "*"), ("sea_state_test", "*"), ("ocean_presets_test", "*"),
            ("ocean_validation_test", "*"), ("jonswap_shape_test", "*"), ("spreading_width_test", "*")]
OPTICS = [("optics_test", "*"), ("fresnel_reference_test", "*")]
OPTICS_GL = [("glsl_twins_gl_test", "*"), ("lake_gl_test", "*")]  # the twin test first: it is the precise one
DISPERSION = [("dispersion_test", "*")] + SPECTRUM
FFT = [("fft_test", "*"), ("ocean_api_test", "*")]
OCEAN = [("query_test", "*"), ("ocean_api_test", "*"), ("ocean_validation_test", "*"), ("query_inverse_test", "*")]
FOAM = [("ocean_simulation_gl_test", "*Foam*:*Jacobian*:*GpuFieldsMatch*:*GpuAndCpu*")]
FOAM_CPU = [("foam_test", "*")] + FOAM  # the sim test first: no context, and it runs on Windows too


def m(id_, file, what, find, replace, tests):
    return {"id": id_, "file": file, "what": what, "find": find, "replace": replace, "tests": tests}


def multi(id_, what, edits, tests):
    """One bug made in several places at once (a formula with two copies)."""
    return {"id": id_, "file": " + ".join(sorted({e[0] for e in edits})), "what": what, "edits": edits,
            "tests": tests}


MUTATIONS = [
    # --- Dispersion (src/sim/dispersion.cpp) ---
    m("disp.tanh_to_atan", "src/sim/dispersion.cpp", "finite depth: tanh(kd) -> atan(kd) (the thesis's misprint)",
      "std::sqrt(restoring * std::tanh(k * depth_m))", "std::sqrt(restoring * std::atan(k * depth_m))", DISPERSION),
    m("disp.depth_2kd", "src/sim/dispersion.cpp", "finite depth: tanh(kd) -> tanh(2kd)",
      "std::sqrt(restoring * std::tanh(k * depth_m))", "std::sqrt(restoring * std::tanh(2.0 * k * depth_m))",
      DISPERSION),
    m("disp.deep_g_over_k", "src/sim/dispersion.cpp", "deep water: g k -> g / k in the restoring force",
      "const double restoring = kGravity * k +", "const double restoring = kGravity / k +", DISPERSION),
    m("disp.capillary_k2", "src/sim/dispersion.cpp", "capillary term sigma/rho k^3 -> k^2",
      "(capillary ? kCapillaryCoeff * k * k * k : 0.0)", "(capillary ? kCapillaryCoeff * k * k : 0.0)",
      DISPERSION),
    m("disp.cg_factor2", "src/sim/dispersion.cpp", "group velocity: drop the 1/2 of d(omega^2)/dk = 2 omega c_g",
      "return num_over_k / (2.0 * omega / k);", "return num_over_k / (omega / k);", DISPERSION),
    # --- Phillips (src/sim/spectrum_evaluator.cpp) ---
    m("phillips.L_linear", "src/sim/spectrum_evaluator.cpp", "Phillips L = V^2/g -> V/g",
      "phillips_L_ = u * u / kGravity;", "phillips_L_ = u / kGravity;", SPECTRUM),
    m("phillips.k_minus3", "src/sim/spectrum_evaluator.cpp", "Phillips k^-4 -> k^-3 in the k-plane form",
      "/ (k2 * k2) * c * c *", "/ (k2 * k) * c * c *", SPECTRUM),
    m("phillips.cos1", "src/sim/spectrum_evaluator.cpp", "Phillips |k.w|^2 -> |k.w| in the k-plane form",
      "/ (k2 * k2) * c * c *", "/ (k2 * k2) * std::abs(c) *", SPECTRUM),
    m("phillips.norm_pi", "src/sim/spectrum_evaluator.cpp", "Phillips directional norm (pi/2)(1+f) -> pi(1+f)",
      "phillips_norm_ = 1.0 / (0.5 * kPi * (1.0 + d.against_wind_factor));",
      "phillips_norm_ = 1.0 / (kPi * (1.0 + d.against_wind_factor));", SPECTRUM),
    # --- Pierson-Moskowitz ---
    m("pm.beta_125", "src/sim/spectrum_internal.hpp", "PM beta 0.74 -> 1.25 (JONSWAP's 5/4)",
      "kPmBeta = 0.74;", "kPmBeta = 1.25;", SPECTRUM),
    m("pm.exp_q2", "src/sim/spectrum_evaluator.cpp", "PM exp(-beta (w0/w)^4) -> exp(-beta (w0/w)^2)",
      "std::exp(-detail::kPmBeta * q2 * q2)", "std::exp(-detail::kPmBeta * q2)", SPECTRUM),
    m("pm.u195", "src/sim/spectrum_internal.hpp", "PM wind at 19.5 m taken as U10 (1.026 -> 1)",
      "kU195OverU10 = 1.026;", "kU195OverU10 = 1.0;", SPECTRUM),
    # --- JONSWAP ---
    m("jonswap.sigma_2s2", "src/sim/spectrum_evaluator.cpp", "JONSWAP peak width 2 sigma^2 -> sigma^2 (evaluator)",
      "/ (2.0 * sigma * sigma));", "/ (sigma * sigma));", SPECTRUM),
    m("jonswap.sigma_2s2_table", "src/sim/spectrum.cpp", "JONSWAP peak width 2 sigma^2 -> sigma^2 (I(gamma) table)",
      "/ (2.0 * sigma * sigma));", "/ (sigma * sigma));", SPECTRUM),
    multi("jonswap.sigma_2s2_both", "JONSWAP peak width 2 sigma^2 -> sigma^2 in both copies (issue 12's survivor)",
          [("src/sim/spectrum_evaluator.cpp", "/ (2.0 * sigma * sigma));", "/ (sigma * sigma));"),
           ("src/sim/spectrum.cpp", "/ (2.0 * sigma * sigma));", "/ (sigma * sigma));")], SPECTRUM),
    m("jonswap.sigma_b", "src/sim/spectrum_internal.hpp", "JONSWAP sigma_b 0.09 -> 0.07",
      "kJonswapSigmaAbove = 0.09;", "kJonswapSigmaAbove = 0.07;", SPECTRUM),
    m("jonswap.sigma_swap", "src/sim/spectrum_evaluator.cpp", "JONSWAP sigma_a/sigma_b sides swapped",
      "x <= 1.0 ? detail::kJonswapSigmaBelow : detail::kJonswapSigmaAbove",
      "x <= 1.0 ? detail::kJonswapSigmaAbove : detail::kJonswapSigmaBelow", SPECTRUM),
    m("jonswap.alpha_sign", "src/sim/spectrum_evaluator.cpp", "JONSWAP alpha = 0.076 x^-0.22 -> x^+0.22",
      "0.076 * std::pow(x, -0.22)", "0.076 * std::pow(x, 0.22)", SPECTRUM),
    m("jonswap.omega_p_exp", "src/sim/spectrum_evaluator.cpp", "JONSWAP omega_p ~ x^-1/3 -> x^-1/4",
      "22.0 * kGravity / u * std::pow(x, -1.0 / 3.0)", "22.0 * kGravity / u * std::pow(x, -1.0 / 4.0)", SPECTRUM),
    m("jonswap.five_quarters", "src/sim/spectrum_evaluator.cpp", "JONSWAP exp(-5/4 x^-4) -> exp(-x^-4)",
      "return std::exp(-1.25 / x4 - 5.0 * std::log(x) + r * log_gamma);",
      "return std::exp(-1.0 / x4 - 5.0 * std::log(x) + r * log_gamma);", SPECTRUM),
    # --- TMA ---
    m("tma.phi_factor2", "src/sim/spectrum.cpp", "TMA Kitaigorodskii Phi: drop the 2 in omega^5/(2 g^2 k^3 c_g)",
      "w2 * w2 * omega / (2.0 * kGravity * kGravity * k * k * k * cg)",
      "w2 * w2 * omega / (kGravity * kGravity * k * k * k * cg)", SPECTRUM),
    m("tma.phi_k2", "src/sim/spectrum_evaluator.cpp", "TMA Phi in the evaluator: k^3 -> k^2",
      "(2.0 * kGravity * kGravity * gravity_k * gravity_k * gravity_k * gravity_cg)",
      "(2.0 * kGravity * kGravity * gravity_k * gravity_k * gravity_cg)", SPECTRUM),
    # --- Spreading (src/sim/spreading.cpp, spectrum_evaluator.cpp) ---
    m("spread.cos2s_norm", "src/sim/spreading.cpp", "cos-2s norm 2 sqrt(pi) -> 2 pi",
      "- std::log(2.0 * std::sqrt(kPi)); }", "- std::log(2.0 * kPi); }", SPECTRUM),
    m("spread.cos2s_power", "src/sim/spectrum_evaluator.cpp", "cos-2s: cos^2s(theta/2) -> cos^s(theta/2) (evaluator)",
      "return std::exp(log_norm + 2.0 * s * std::log(c));", "return std::exp(log_norm + s * std::log(c));",
      SPECTRUM),
    m("spread.db_prefactor", "src/sim/spreading.cpp", "Donelan-Banner norm beta/(2 tanh(beta pi)) -> beta/(2 tanh beta)",
      "beta / (2.0 * std::tanh(beta * kPi))", "beta / (2.0 * std::tanh(beta))", SPECTRUM),
    m("spread.db_low_branch", "src/sim/spreading.cpp", "Donelan-Banner beta = 2.61 r^1.3 -> r^-1.3 below the peak",
      "return 2.61 * std::pow(r, 1.3);", "return 2.61 * std::pow(r, -1.3);", SPECTRUM),
    m("spread.hasselmann_mu", "src/sim/spreading.cpp", "Hasselmann mu = -2.33 - 1.45(U/cp - 1.17): sign of 1.45",
      "-2.33 - 1.45 * (u_over_cp - 1.17)", "-2.33 + 1.45 * (u_over_cp - 1.17)", SPECTRUM),
    # --- Optics (src/sim/optics.cpp) ---
    m("optics.schlick_pow6", "src/sim/optics.cpp", "Schlick exponent 5 -> 6",
      "return f0 + (1.0 - f0) * c2 * c2 * c;", "return f0 + (1.0 - f0) * c2 * c2 * c2;", OPTICS),
    m("optics.schlick_pow4", "src/sim/optics.cpp", "Schlick exponent 5 -> 4",
      "return f0 + (1.0 - f0) * c2 * c2 * c;", "return f0 + (1.0 - f0) * c2 * c2;", OPTICS),
    m("optics.schlick_no_1mf", "src/sim/optics.cpp", "Schlick: drop the (1 - f) factor",
      "return f0 + (1.0 - f0) * c2 * c2 * c;", "return f0 + c2 * c2 * c;", OPTICS),
    m("optics.f0_unsquared", "src/sim/optics.cpp", "f = ((1-n)/(1+n))^2 -> (1-n)/(1+n), unsquared",
      "  return r * r;\n}", "  return r;\n}", OPTICS),
    m("optics.exact_rs_swap", "src/sim/optics.cpp", "exact Fresnel: n1/n2 swapped in Rs",
      "const double rs = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);",
      "const double rs = (n2 * ci - n1 * ct) / (n2 * ci + n1 * ct);", OPTICS),
    m("optics.exact_rp_cos", "src/sim/optics.cpp", "exact Fresnel: cos_i/cos_t swapped in Rp (Rp = Rs)",
      "const double rp = (n1 * ct - n2 * ci) / (n1 * ct + n2 * ci);",
      "const double rp = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);", OPTICS),
    m("optics.snell_inverted", "src/sim/optics.cpp", "Snell: n1/n2 -> n2/n1",
      "const double s = n1 / n2 * std::sin(theta_i);", "const double s = n2 / n1 * std::sin(theta_i);", OPTICS),
    m("optics.tir_eta1", "src/sim/optics.cpp", "Schlick TIR: sin^2 t = eta^2 (1 - c^2) -> eta (1 - c^2)",
      "const double sin2_t = eta * eta * (1.0 - c * c);", "const double sin2_t = eta * (1.0 - c * c);", OPTICS),
    m("optics.refract_sign", "src/sim/optics.cpp", "refract: eta I - (eta d + sqrt k) N -> (eta d - sqrt k)",
      "(eta * d + std::sqrt(k)) * normal", "(eta * d - std::sqrt(k)) * normal", OPTICS),
    # --- The GLSL optics twin (shaders/common/optics.glsl) ---
    m("glsl.schlick_pow6", "shaders/common/optics.glsl", "GLSL Schlick exponent 5 -> 6",
      "return f0 + (1.0 - f0) * c2 * c2 * c;", "return f0 + (1.0 - f0) * c2 * c2 * c2;", OPTICS_GL),
    m("glsl.exact_rp_cos", "shaders/common/optics.glsl", "GLSL exact Fresnel: Rp = Rs",
      "float rp = (n1 * ct - n2 * ci) / (n1 * ct + n2 * ci);", "float rp = (n1 * ci - n2 * ct) / (n1 * ci + n2 * ct);",
      OPTICS_GL),
    m("glsl.tir_eta1", "shaders/common/optics.glsl", "GLSL Schlick TIR: eta^2 -> eta",
      "float sin2_t = eta * eta * (1.0 - c * c);", "float sin2_t = eta * (1.0 - c * c);", OPTICS_GL),
    m("glsl.f0_unsquared", "shaders/common/optics.glsl", "GLSL f0 unsquared",
      "  return r * r;\n}", "  return r;\n}", OPTICS_GL),
    # --- FFT (src/sim/fft.cpp) and its scaling into metres (cascade.cpp) ---
    m("fft.twiddle_sign", "src/sim/fft.cpp", "Stockham twiddles e^{-i..} -> e^{+i..}",
      "const double angle = -2.0 * std::numbers::pi * static_cast<double>(r * p)",
      "const double angle = 2.0 * std::numbers::pi * static_cast<double>(r * p)", FFT),
    m("fft.c2r_twiddle_sign", "src/sim/fft.cpp", "complex-to-real post-twiddles e^{+i..} -> e^{-i..}",
      "const double angle = 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);",
      "const double angle = -2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);", FFT),
    m("fft.amplitude_scale", "src/sim/cascade.cpp", "amplitude a(k) = sqrt(F) dk / 2 -> sqrt(F) dk (scaling x2)",
      "const double amp = 0.5 * std::sqrt(F) * dk;", "const double amp = std::sqrt(F) * dk;", OCEAN),
    # --- Jacobian, query Newton step ---
    m("jacobian.cpu_sign", "src/sim/cascade_evolve.cpp", "cascade Jacobian - Dxz^2 -> + Dxz^2",
      "(1.0f + dzz[i]) - dxz[i] * dxz[i];", "(1.0f + dzz[i]) + dxz[i] * dxz[i];",
      OCEAN + [("ocean_export_test", "*")]),
    m("jacobian.query_sign", "src/sim/query.cpp", "query Jacobian - Dxz^2 -> + Dxz^2",
      "const double J = (1.0 + s.dxx) * (1.0 + s.dzz) - s.dxz * s.dxz;",
      "const double J = (1.0 + s.dxx) * (1.0 + s.dzz) + s.dxz * s.dxz;", OCEAN),
    m("query.newton_swap", "src/sim/query.cpp", "Newton step: a and d swapped in the 2x2 inverse",
      "ddx = (d * rx - b * rz) / det;", "ddx = (a * rx - b * rz) / det;", OCEAN),
    m("query.newton_no_det", "src/sim/query.cpp", "Newton step: forgets to divide by det",
      "ddz = (a * rz - b * rx) / det;", "ddz = (a * rz - b * rx);", OCEAN),
    # --- Foam (src/sim/foam.cpp, and the GLSL passes) ---
    m("foam.decay_times", "src/sim/foam.cpp", "foam decay exp(-dt/tau) -> exp(-dt tau)",
      "std::exp(-dt_s / foam.decay_s)", "std::exp(-dt_s * foam.decay_s)", FOAM_CPU),
    m("foam.gain_no_dt", "src/sim/foam.cpp", "foam gain rate dt -> rate",
      "static_cast<float>(foam.rate_per_s * dt_s)", "static_cast<float>(foam.rate_per_s)", FOAM_CPU),
    m("glsl.jacobian_sign", "shaders/ocean_sim/common.glsl", "GLSL Jacobian - Dxz^2 -> + Dxz^2",
      "(1.0 + z34.z) - z34.w * z34.w;", "(1.0 + z34.z) + z34.w * z34.w;", FOAM),
]
