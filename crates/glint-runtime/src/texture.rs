//! Textures for the programs the runtime binds: RGBA8 texels or an image file, sRGB or data.

use crate::{Error, Gpu};

/// How a [`Texture`] is stored and sampled.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TextureOptions {
    /// The texels are sRGB-encoded colours (a photograph, a diffuse map): sampling decodes
    /// them to linear. `false` for data (normal maps, specular masks).
    pub srgb: bool,
    /// Nearest-texel sampling instead of bilinear.
    pub nearest: bool,
}

impl Default for TextureOptions {
    fn default() -> Self {
        TextureOptions {
            srgb: true,
            nearest: false,
        }
    }
}

/// A 2D texture and the sampler it is sampled with (repeat addressing, as GL's default).
#[derive(Debug)]
pub struct Texture {
    pub texture: wgpu::Texture,
    pub(crate) view: wgpu::TextureView,
    pub(crate) sampler: wgpu::Sampler,
}

impl Texture {
    /// A texture of `width x height` RGBA8 texels, the first row at the top (`v = 0`).
    ///
    /// # Panics
    /// When `rgba` does not hold `4 * width * height` bytes.
    pub fn from_rgba8(
        gpu: &Gpu,
        width: u32,
        height: u32,
        rgba: &[u8],
        options: TextureOptions,
    ) -> Self {
        assert_eq!(
            rgba.len(),
            4 * width as usize * height as usize,
            "RGBA8 texels"
        );
        let format = if options.srgb {
            wgpu::TextureFormat::Rgba8UnormSrgb
        } else {
            wgpu::TextureFormat::Rgba8Unorm
        };
        let size = wgpu::Extent3d {
            width,
            height,
            depth_or_array_layers: 1,
        };
        let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("texture"),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        gpu.queue.write_texture(
            texture.as_image_copy(),
            rgba,
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(4 * width),
                rows_per_image: Some(height),
            },
            size,
        );
        let filter = if options.nearest {
            wgpu::FilterMode::Nearest
        } else {
            wgpu::FilterMode::Linear
        };
        let sampler = gpu.device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("texture"),
            address_mode_u: wgpu::AddressMode::Repeat,
            address_mode_v: wgpu::AddressMode::Repeat,
            mag_filter: filter,
            min_filter: filter,
            ..Default::default()
        });
        let view = texture.create_view(&Default::default());
        Texture {
            texture,
            view,
            sampler,
        }
    }

    /// A texture from an image file (PNG), converted to RGBA8.
    ///
    /// # Errors
    /// [`Error::Image`] when the file cannot be read or decoded.
    pub fn load(gpu: &Gpu, path: &std::path::Path, options: TextureOptions) -> Result<Self, Error> {
        let image = Texels::load(path)?;
        Ok(Texture::from_texels(gpu, &image, options))
    }

    /// A texture holding `texels`.
    pub fn from_texels(gpu: &Gpu, texels: &Texels, options: TextureOptions) -> Self {
        Texture::from_rgba8(gpu, texels.width, texels.height, &texels.rgba, options)
    }
}

/// An image's RGBA8 texels on the CPU, the first row at the top: what a [`Texture`] holds, for
/// the f64 reference to sample as the GPU does ([`Texels::sample`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Texels {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Texels {
    /// One texel of `rgba`.
    #[must_use]
    pub fn solid(rgba: [u8; 4]) -> Self {
        Texels {
            width: 1,
            height: 1,
            rgba: rgba.to_vec(),
        }
    }

    /// An image file (PNG), converted to RGBA8.
    ///
    /// # Errors
    /// [`Error::Image`] when the file cannot be read or decoded.
    pub fn load(path: &std::path::Path) -> Result<Self, Error> {
        let image = image::open(path)
            .map_err(|e| Error::Image(path.to_path_buf(), e.to_string()))?
            .to_rgba8();
        let (width, height) = image.dimensions();
        Ok(Texels {
            width,
            height,
            rgba: image.into_raw(),
        })
    }

    /// Texel `(x, y)` (wrapped, as repeat addressing wraps), decoded to `[0, 1]`: through the
    /// sRGB transfer function for colour (RGB; alpha stays linear), divided by 255 for data.
    #[must_use]
    pub fn texel(&self, x: i64, y: i64, srgb: bool) -> [f64; 4] {
        let (w, h) = (i64::from(self.width), i64::from(self.height));
        let i = 4 * (y.rem_euclid(h) * w + x.rem_euclid(w)) as usize;
        let mut out = [0.0; 4];
        for (c, o) in out.iter_mut().enumerate() {
            let v = f64::from(self.rgba[i + c]) / 255.0;
            *o = if srgb && c < 3 { srgb_to_linear(v) } else { v };
        }
        out
    }

    /// The f64 model of what the GPU returns for `texture(sampler, uv)` with this runtime's
    /// samplers (one mip level, bilinear, repeat addressing): texel centres at
    /// `(i + 0.5) / width`, the four texels around `uv` decoded first (sRGB decoding comes
    /// before filtering, as Vulkan, Metal and D3D define it) and weighted by the exact
    /// fractions. Also, per channel, how far the GPU's result may be from it
    /// ([`SAMPLE_ALLOWANCE_DATA`], [`SAMPLE_ALLOWANCE_SRGB`], [`FILTER_WEIGHT`]).
    #[must_use]
    pub fn sample(&self, uv: [f64; 2], srgb: bool) -> ([f64; 4], [f64; 4]) {
        let x = uv[0] * f64::from(self.width) - 0.5;
        let y = uv[1] * f64::from(self.height) - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let t = [
            self.texel(x0, y0, srgb),
            self.texel(x0 + 1, y0, srgb),
            self.texel(x0, y0 + 1, srgb),
            self.texel(x0 + 1, y0 + 1, srgb),
        ];
        let wts = [
            (1.0 - fx) * (1.0 - fy),
            fx * (1.0 - fy),
            (1.0 - fx) * fy,
            fx * fy,
        ];
        let mut value = [0.0; 4];
        let mut allowance = [0.0; 4];
        for c in 0..4 {
            value[c] = (0..4).map(|k| wts[k] * t[k][c]).sum();
            let (lo, hi) = t
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                    (lo.min(v[c]), hi.max(v[c]))
                });
            let spread = hi - lo;
            allowance[c] = if srgb && c < 3 {
                SAMPLE_ALLOWANCE_SRGB + spread * FILTER_WEIGHT
            } else if spread > 0.0 {
                SAMPLE_ALLOWANCE_DATA
            } else {
                0.0
            };
        }
        (value, allowance)
    }
}

/// The quantum of a bilinear filter's weights: 2^-8, as most GPUs (Vulkan requires
/// `subTexelPrecisionBits` of at least 4); a result moves by at most the spread of the four
/// texels times it.
pub const FILTER_WEIGHT: f64 = 1.0 / 256.0;

/// How far a filtered 8-bit data texel may be from the exact blend, where the four texels
/// differ: one unit of the format (1/255). llvmpipe filters `Rgba8Unorm` in 8-bit fixed point,
/// weights and result (measured: 256 distinct results across a ramp between two texels, off by
/// up to 0.0034); where the four are equal the result is the texel, exactly.
pub const SAMPLE_ALLOWANCE_DATA: f64 = 1.0 / 255.0;

/// How far a decoded sRGB texel may be from the exact transfer function: llvmpipe decodes
/// with an approximation, measured off by up to 1.19e-3 over the 256 codes (it filters sRGB
/// texels in f32 after decoding).
pub const SAMPLE_ALLOWANCE_SRGB: f64 = 1.5e-3;

/// The sRGB electro-optical transfer function (IEC 61966-2-1), exactly.
#[must_use]
pub fn srgb_to_linear(v: f64) -> f64 {
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bilinear_weights_texel_centres_and_wraps() {
        let t = Texels {
            width: 2,
            height: 1,
            rgba: vec![0, 0, 0, 255, 255, 255, 255, 255],
        };
        // At a texel's centre, that texel; halfway between centres, the mean.
        assert_eq!(t.sample([0.25, 0.5], false).0[0], 0.0);
        assert_eq!(t.sample([0.75, 0.5], false).0[0], 1.0);
        assert!((t.sample([0.5, 0.5], false).0[0] - 0.5).abs() < 1e-12);
        // Repeat: at u = 0 halfway between the last texel and the first.
        assert!((t.sample([0.0, 0.5], false).0[0] - 0.5).abs() < 1e-12);
        // sRGB decodes before filtering: the mean of 0 and 1, not of the encoded values.
        let grey = Texels {
            width: 2,
            height: 1,
            rgba: vec![0, 0, 0, 255, 188, 188, 188, 255],
        };
        let (v, allowance) = grey.sample([0.5, 0.5], true);
        assert!((v[0] - 0.5 * srgb_to_linear(188.0 / 255.0)).abs() < 1e-12);
        assert_eq!(v[3], 1.0);
        let spread = srgb_to_linear(188.0 / 255.0);
        assert!((allowance[0] - (SAMPLE_ALLOWANCE_SRGB + spread * FILTER_WEIGHT)).abs() < 1e-15);
        // Alpha is 255 in both texels: exact.
        assert_eq!(allowance[3], 0.0);
        // Data: an allowance only where the texels differ.
        assert_eq!(t.sample([0.25, 0.5], false).1[0], SAMPLE_ALLOWANCE_DATA);
        assert_eq!(Texels::solid([9; 4]).sample([0.3, 0.7], false).1, [0.0; 4]);
    }

    #[test]
    fn srgb_transfer_matches_its_definition_at_known_points() {
        assert_eq!(srgb_to_linear(0.0), 0.0);
        assert!((srgb_to_linear(1.0) - 1.0).abs() < 1e-15);
        // 0.5 encodes about 0.214 (IEC 61966-2-1 tables).
        assert!((srgb_to_linear(0.5) - 0.214_041).abs() < 1e-6);
    }
}
