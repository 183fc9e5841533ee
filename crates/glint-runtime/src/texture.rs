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
        let image = image::open(path)
            .map_err(|e| Error::Image(path.to_path_buf(), e.to_string()))?
            .to_rgba8();
        let (w, h) = image.dimensions();
        Ok(Texture::from_rgba8(gpu, w, h, image.as_raw(), options))
    }
}
