// The sky passes' std140 blocks from the sky model and the draw's
// parameters (internal to marea::gl; GL-free). src/gl/sky.cpp uploads
// them; tests/gl/glsl_twins_gl_test.cpp fills the PreethamSky block with
// the same function, so the twin test checks what the renderer sends.
#pragma once

#include <glm/mat4x4.hpp>

#include "frame_constants.hpp"
#include "marea/gl/sky.hpp"
#include "marea/atmosphere_sky.hpp"
#include "marea/sky_model.hpp"
#include "marea/view.hpp"
#include "uniform_blocks.hpp"

namespace marea::gl::detail {

// The Perez coefficients, zenith, normalisation and dimming of `m`, its
// sun held on the horizon when below it (as PreethamSky::radiance does),
// and the ground radiance.
PreethamSkyBlock preetham_sky_block(const PreethamSky& m);

// The physical sky's sun (as AtmosphereSky::sky_view_uv takes it) and ground.
AtmosphereSkyBlock atmosphere_sky_block(const AtmosphereSky& m);

// The direction set-up of sky/fullscreen.vert: the inverse of
// `view_proj_rotation` (a view without translation) and the far and near
// NDC z of `depth`.
SkyViewBlock sky_view_block(const glm::mat4& view_proj_rotation, const DepthConvention& depth = {});

// The skybox's sun disc, the model's (SkyModel::sun_disc(); a radius of 0
// there takes p.sun_disc_radius_deg): centre radiance = irradiance / solid
// angle of the disc (divided by the mean of the limb law over the disc when
// the model conserves irradiance), capped below the half-float maximum so
// captures stay finite; no disc when the sun is more than ~1 degree below
// the horizon.
SkyboxBlock skybox_block(const SkyModel& m, const SkyDrawParams& p);

}  // namespace marea::gl::detail
