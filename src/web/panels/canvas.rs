//! The plotters backend of the page's plotted panels (live plots, stance
//! pattern, branches): plotters-canvas's [`CanvasBackend`], drawing the
//! same, with two costs of a redraw taken out.
//!
//! - Text sizes are remembered by (font, text). plotters measures a text
//!   on the web by adding a `<span>` to the page and reading its box: a
//!   layout of the page for every label measured, each frame (the largest
//!   part of a live-plots redraw in Firefox). The size of a text in a
//!   font does not change while the page runs (its fonts are the system's,
//!   [`bslip::plot::FONT`]), so the first measurement stands; the page's
//!   language is part of the key (it can choose the fallback fonts).
//! - A text's font and fill colour, a line's colour and width, are set on
//!   the context only when they differ from the last ones set (the context
//!   parses each font and colour it is given).
//! - A path is stroked thinned ([`bslip::plot::thin`]): the same segments
//!   in whole pixels, without repeated points and straight runs' middles
//!   (antialiasing differs by a few levels on ~1 % of a curve's pixels).
//!
//! tests/browser/web.rs checks both against plotters-canvas's own.

use plotters::prelude::*;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingErrorKind, FontTransform,
};
use plotters_canvas::CanvasBackend;
use std::cell::RefCell;
use wasm_bindgen::JsCast;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// A failure of the canvas (what the browser threw, as text).
#[derive(Debug)]
pub struct CanvasFault(String);

impl std::fmt::Display for CanvasFault {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for CanvasFault {}

type Fail = DrawingErrorKind<CanvasFault>;

/// plotters-canvas's failure as this backend's.
fn cast<E: std::error::Error + Send + Sync>(e: DrawingErrorKind<E>) -> Fail {
    match e {
        DrawingErrorKind::DrawingError(e) => {
            DrawingErrorKind::DrawingError(CanvasFault(e.to_string()))
        }
        DrawingErrorKind::FontError(f) => DrawingErrorKind::FontError(f),
    }
}

/// How many (font, text) sizes are remembered; past that the memory starts
/// afresh (the tick labels of a scrolling time axis are new texts).
const REMEMBERED: usize = 512;

/// A remembered size: the page's language and the CSS font, the text,
/// (width, height) in pixels.
type Size = (String, String, (u32, u32));

thread_local! {
    /// The sizes plotters measured.
    static SIZES: RefCell<Vec<Size>> = const { RefCell::new(Vec::new()) };
}

/// The CSS font of a text style, as plotters-canvas sets it.
fn css_font<S: BackendTextStyle>(style: &S) -> String {
    format!(
        "{} {}px {}",
        style.style().as_str(),
        style.size(),
        style.family().as_str()
    )
}

fn css_color(color: BackendColor) -> String {
    let (r, g, b) = color.rgb;
    format!("rgba({},{},{},{})", r, g, b, color.alpha)
}

/// A canvas as a plotters backend; see the module documentation.
pub struct Canvas {
    inner: CanvasBackend,
    ctx: CanvasRenderingContext2d,
    /// The page's language (`<html lang>`) when the backend was made.
    lang: String,
    /// The font and fill colour last set by [`DrawingBackend::draw_text`].
    font: Option<String>,
    fill: Option<String>,
    /// The line colour and width last set by a line or a path.
    stroke: Option<(String, f64)>,
}

impl Canvas {
    /// On `canvas` (None without a 2D context).
    pub fn on(canvas: &HtmlCanvasElement) -> Option<Canvas> {
        let ctx = canvas
            .get_context("2d")
            .ok()??
            .dyn_into::<CanvasRenderingContext2d>()
            .ok()?;
        Some(Canvas {
            inner: CanvasBackend::with_canvas_object(canvas.clone())?,
            ctx,
            lang: web_sys::window()
                .and_then(|w| w.document())
                .and_then(|d| d.document_element())
                .and_then(|e| e.get_attribute("lang"))
                .unwrap_or_default(),
            font: None,
            fill: None,
            stroke: None,
        })
    }

    /// plotters-canvas's own drawing, which sets the context's fill and
    /// line styles: unknown after.
    fn filled(&mut self) -> &mut CanvasBackend {
        (self.fill, self.stroke) = (None, None);
        &mut self.inner
    }

    /// Sets the line style of `style` (plotters-canvas's `set_line_style`).
    fn line_style<S: BackendStyle>(&mut self, style: &S) {
        let want = (css_color(style.color()), f64::from(style.stroke_width()));
        if self.stroke.as_ref() != Some(&want) {
            self.ctx.set_stroke_style_str(&want.0);
            self.ctx.set_line_width(want.1);
            self.stroke = Some(want);
        }
    }
}

/// plotters-canvas's half-pixel shift of a horizontal or vertical line (a
/// sharp line of odd width).
fn fine_hor_ver_lines(from: BackendCoord, end: BackendCoord) -> ((f64, f64), (f64, f64)) {
    let mut from = (f64::from(from.0), f64::from(from.1));
    let mut end = (f64::from(end.0), f64::from(end.1));
    if from.0 == end.0 {
        from.0 -= 0.5;
        end.0 -= 0.5;
    }
    if from.1 == end.1 {
        from.1 -= 0.5;
        end.1 -= 0.5;
    }
    (from, end)
}

impl DrawingBackend for Canvas {
    type ErrorType = CanvasFault;

    fn get_size(&self) -> (u32, u32) {
        self.inner.get_size()
    }

    fn ensure_prepared(&mut self) -> Result<(), Fail> {
        self.inner.ensure_prepared().map_err(cast)
    }

    fn present(&mut self) -> Result<(), Fail> {
        self.inner.present().map_err(cast)
    }

    fn draw_pixel(&mut self, point: BackendCoord, color: BackendColor) -> Result<(), Fail> {
        self.filled().draw_pixel(point, color).map_err(cast)
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), Fail> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let (from, to) = fine_hor_ver_lines(from, to);
        self.line_style(style);
        let c = &self.ctx;
        c.begin_path();
        c.move_to(from.0, from.1);
        c.line_to(to.0, to.1);
        c.stroke();
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), Fail> {
        self.filled()
            .draw_rect(upper_left, bottom_right, style, fill)
            .map_err(cast)
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), Fail> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let path = bslip::plot::thin::thin_path(path);
        self.ctx.begin_path();
        if let Some((first, rest)) = path.split_first() {
            self.line_style(style);
            let c = &self.ctx;
            c.move_to(f64::from(first.0), f64::from(first.1));
            for p in rest {
                c.line_to(f64::from(p.0), f64::from(p.1));
            }
        }
        self.ctx.stroke();
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), Fail> {
        self.filled()
            .draw_circle(center, radius, style, fill)
            .map_err(cast)
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        vert: I,
        style: &S,
    ) -> Result<(), Fail> {
        self.filled().fill_polygon(vert, style).map_err(cast)
    }

    /// plotters-canvas's text, with the font and colour set only when
    /// they change.
    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), Fail> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        let degree = match style.transform() {
            FontTransform::None => 0.0,
            FontTransform::Rotate90 => 90.0,
            FontTransform::Rotate180 => 180.0,
            FontTransform::Rotate270 => 270.0,
        } / 180.0
            * std::f64::consts::PI;
        let c = &self.ctx;
        let (mut x, mut y) = (f64::from(pos.0), f64::from(pos.1));
        if degree != 0.0 {
            c.save();
            let _ = c.translate(x, y);
            let _ = c.rotate(degree);
            (x, y) = (0.0, 0.0);
        }
        c.set_text_baseline(match style.anchor().v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        });
        c.set_text_align(match style.anchor().h_pos {
            HPos::Left => "start",
            HPos::Right => "end",
            HPos::Center => "center",
        });
        let fill = css_color(color);
        if self.fill.as_ref() != Some(&fill) {
            c.set_fill_style_str(&fill);
            self.fill = Some(fill);
        }
        let font = css_font(style);
        if self.font.as_ref() != Some(&font) {
            c.set_font(&font);
            self.font = Some(font);
        }
        let drawn = c.fill_text(text, x, y);
        if degree != 0.0 {
            // restore() brings back the font and fill of before save().
            c.restore();
            (self.font, self.fill) = (None, None);
        }
        drawn.map_err(|e| {
            DrawingErrorKind::DrawingError(CanvasFault(
                e.as_string().unwrap_or_else(|| "fillText failed".into()),
            ))
        })
    }

    /// plotters' estimate (a measured `<span>`), remembered by (font, text).
    fn estimate_text_size<S: BackendTextStyle>(
        &self,
        text: &str,
        style: &S,
    ) -> Result<(u32, u32), Fail> {
        let font = format!("{} {}", self.lang, css_font(style));
        let known = SIZES.with_borrow(|sizes| {
            sizes
                .iter()
                .find(|(f, t, _)| *f == font && t == text)
                .map(|e| e.2)
        });
        if let Some(size) = known {
            return Ok(size);
        }
        let size = self.inner.estimate_text_size(text, style).map_err(cast)?;
        SIZES.with_borrow_mut(|sizes| {
            if sizes.len() >= REMEMBERED {
                sizes.clear();
            }
            sizes.push((font, text.to_string(), size));
        });
        Ok(size)
    }

    fn blit_bitmap(
        &mut self,
        pos: BackendCoord,
        (iw, ih): (u32, u32),
        src: &[u8],
    ) -> Result<(), Fail> {
        self.inner.blit_bitmap(pos, (iw, ih), src).map_err(cast)
    }
}
