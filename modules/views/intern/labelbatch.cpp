#include "labelbatch.h"

#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPainter>
#include <QPainterPath>

#include <osg/BlendFunc>
#include <osg/Depth>
#include <osg/Image>
#include <osg/Program>
#include <osg/Shader>
#include <osg/Uniform>

#include <algorithm>
#include <cstring>
#include <string>

namespace kinema {

namespace {

constexpr int kCellWidth = 32;
constexpr int kCellHeight = 64;
constexpr int kCells = 16;
constexpr int kCapLeft = 10, kMiddle = 11, kCapRight = 12;

const char* const kVertexShader = R"(#version 120
void main()
{
    // Anchor into view space, then the corner's offset there: the quad faces
    // the camera and keeps its size in scene units.
    vec4 anchor = gl_ModelViewMatrix * gl_Vertex;
    anchor.xyz += gl_MultiTexCoord1.xyz;
    gl_Position = gl_ProjectionMatrix * anchor;
    gl_TexCoord[0] = gl_MultiTexCoord0;
    gl_FrontColor = gl_Color;
}
)";

const char* const kFragmentShader = R"(#version 120
uniform sampler2D atlas;
void main()
{
    vec4 texel = texture2D(atlas, gl_TexCoord[0].xy);
    gl_FragColor = vec4(gl_Color.rgb * texel.rgb, gl_Color.a * texel.a);
}
)";

}  // namespace

DigitAtlas DigitAtlas::create()
{
    QImage image(kCellWidth * kCells, kCellHeight, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    QFont font;
    font.setPixelSize(44);
    font.setBold(true);
    font.setStyleHint(QFont::SansSerif);
    painter.setFont(font);
    painter.setPen(Qt::white);
    const QFontMetricsF metrics(font);
    double advance = 0.0;
    for (int d = 0; d < 10; ++d) {
        const QString digit = QString::number(d);
        advance = std::max(advance, metrics.horizontalAdvance(digit));
        painter.drawText(QRectF(d * kCellWidth, 0, kCellWidth, kCellHeight), Qt::AlignCenter, digit);
    }
    // The icon: a rounded box over three cells; the middle one is stretched.
    // A grey rim (the tint multiplies it) keeps light icons apart on a light
    // figure.
    const QRectF box(kCapLeft * kCellWidth + 2.5, 2.5, 3 * kCellWidth - 5.0, kCellHeight - 5.0);
    QPainterPath path;
    path.addRoundedRect(box, 18, 18);
    painter.fillPath(path, QColor(255, 255, 255));
    painter.setPen(QPen(QColor(150, 150, 150), 3.0));
    painter.drawPath(path);
    painter.end();

    // Straight alpha, bottom row first (OpenGL's texture origin).
    const QImage rgba = image.convertToFormat(QImage::Format_RGBA8888).mirrored();
    osg::ref_ptr<osg::Image> osgImage = new osg::Image;
    osgImage->allocateImage(rgba.width(), rgba.height(), 1, GL_RGBA, GL_UNSIGNED_BYTE);
    for (int y = 0; y < rgba.height(); ++y)
        std::memcpy(osgImage->data(0, y), rgba.constScanLine(y), size_t(rgba.width()) * 4);

    DigitAtlas atlas;
    atlas.texture = new osg::Texture2D(osgImage.get());
    atlas.texture->setFilter(osg::Texture::MIN_FILTER, osg::Texture::LINEAR_MIPMAP_LINEAR);
    atlas.texture->setFilter(osg::Texture::MAG_FILTER, osg::Texture::LINEAR);
    atlas.texture->setWrap(osg::Texture::WRAP_S, osg::Texture::CLAMP_TO_EDGE);
    atlas.texture->setWrap(osg::Texture::WRAP_T, osg::Texture::CLAMP_TO_EDGE);
    atlas.texture->setResizeNonPowerOfTwoHint(false);
    atlas.advance = float(std::clamp(advance / kCellWidth, 0.3, 1.0));
    return atlas;
}

LabelBatch::LabelBatch(const DigitAtlas& atlas)
    : m_atlas(atlas), m_geometry(new osg::Geometry), m_vertices(new osg::Vec3Array), m_uv(new osg::Vec2Array),
      m_offsets(new osg::Vec3Array), m_colours(new osg::Vec4Array), m_quads(new osg::DrawArrays(GL_QUADS, 0, 0))
{
    m_geometry->setUseDisplayList(false);
    m_geometry->setUseVertexBufferObjects(true);
    m_geometry->setVertexArray(m_vertices.get());
    m_geometry->setTexCoordArray(0, m_uv.get(), osg::Array::BIND_PER_VERTEX);
    m_geometry->setTexCoordArray(1, m_offsets.get(), osg::Array::BIND_PER_VERTEX);
    m_geometry->setColorArray(m_colours.get(), osg::Array::BIND_PER_VERTEX);
    m_geometry->addPrimitiveSet(m_quads.get());
}

void LabelBatch::addQuad(const osg::Vec3& anchor, float x0, float y0, float x1, float y1, int cell,
                         const osg::Vec4& colour)
{
    // Half a texel in, so linear filtering never reads the neighbouring cell.
    const float u0 = (cell * kCellWidth + 0.5f) / float(kCellWidth * kCells);
    const float u1 = ((cell + 1) * kCellWidth - 0.5f) / float(kCellWidth * kCells);
    const float v0 = 0.5f / kCellHeight, v1 = 1.0f - 0.5f / kCellHeight;
    const osg::Vec2 uv[4] = {{u0, v0}, {u1, v0}, {u1, v1}, {u0, v1}};
    const osg::Vec3 offset[4] = {{x0, y0, 0}, {x1, y0, 0}, {x1, y1, 0}, {x0, y1, 0}};
    for (int i = 0; i < 4; ++i) {
        m_vertices->push_back(anchor);
        m_uv->push_back(uv[i]);
        m_offsets->push_back(offset[i]);
        m_colours->push_back(colour);
    }
}

osg::Vec2 LabelBatch::measure(int number, float height) const
{
    const std::string digits = std::to_string(std::max(0, number));
    const float cellWidth = height * float(kCellWidth) / kCellHeight;
    const float content = cellWidth * m_atlas.advance * float(digits.size());
    const float padding = 0.45f * cellWidth;
    return osg::Vec2(0.5f * std::max(content + 2.0f * padding, 2.0f * cellWidth), 0.5f * height);
}

int LabelBatch::add(const osg::Vec3& anchor, int number, float height, const Style& style)
{
    const std::string digits = std::to_string(std::max(0, number));
    const float cellWidth = height * float(kCellWidth) / kCellHeight;
    const float advance = cellWidth * m_atlas.advance;
    const float content = advance * float(digits.size());
    const osg::Vec2 half = measure(number, height);
    const float h = half.y(), w = half.x();

    Label label;
    label.anchor = anchor;
    label.half = osg::Vec2(w, h);
    label.first = m_vertices->size();
    if (style.withBackground) {
        addQuad(anchor, -w, -h, -w + cellWidth, h, kCapLeft, style.background);
        addQuad(anchor, -w + cellWidth, -h, w - cellWidth, h, kMiddle, style.background);
        addQuad(anchor, w - cellWidth, -h, w, h, kCapRight, style.background);
        label.backgroundQuads = 3;
    }
    float x = -0.5f * content - 0.5f * (cellWidth - advance);
    for (char c : digits) {
        addQuad(anchor, x, -h, x + cellWidth, h, c - '0', style.text);
        x += advance;
    }
    label.digitQuads = int(digits.size());
    m_labels.push_back(label);

    m_quads->setCount(int(m_vertices->size()));
    m_quads->dirty();
    for (osg::Array* a : {static_cast<osg::Array*>(m_vertices.get()), static_cast<osg::Array*>(m_uv.get()),
                          static_cast<osg::Array*>(m_offsets.get()), static_cast<osg::Array*>(m_colours.get())})
        a->dirty();
    // The corners leave the anchors (the bound OSG computes): widen the bound
    // so culling keeps a label whose anchor is just off screen.
    const float reach = std::max(w, h);
    m_bound.expandBy(anchor - osg::Vec3(reach, reach, reach));
    m_bound.expandBy(anchor + osg::Vec3(reach, reach, reach));
    m_geometry->setInitialBound(m_bound);
    m_geometry->dirtyBound();
    return int(m_labels.size()) - 1;
}

void LabelBatch::setStyle(int slot, const Style& style)
{
    if (slot < 0 || slot >= size())
        return;
    const Label& label = m_labels[slot];
    unsigned v = label.first;
    for (int q = 0; q < label.backgroundQuads; ++q)
        for (int i = 0; i < 4; ++i)
            (*m_colours)[v++] = style.background;
    for (int q = 0; q < label.digitQuads; ++q)
        for (int i = 0; i < 4; ++i)
            (*m_colours)[v++] = style.text;
    m_colours->dirty();
}

osg::Vec2 LabelBatch::halfExtent(int slot) const
{
    return slot >= 0 && slot < size() ? m_labels[slot].half : osg::Vec2();
}

osg::Vec3 LabelBatch::anchor(int slot) const
{
    return slot >= 0 && slot < size() ? m_labels[slot].anchor : osg::Vec3();
}

osg::ref_ptr<osg::StateSet> labelState(const DigitAtlas& atlas)
{
    osg::ref_ptr<osg::StateSet> state = new osg::StateSet;
    osg::ref_ptr<osg::Program> program = new osg::Program;
    program->addShader(new osg::Shader(osg::Shader::VERTEX, kVertexShader));
    program->addShader(new osg::Shader(osg::Shader::FRAGMENT, kFragmentShader));
    state->setAttributeAndModes(program.get());
    state->addUniform(new osg::Uniform("atlas", 0));
    state->setTextureAttributeAndModes(0, atlas.texture.get());
    state->setMode(GL_LIGHTING, osg::StateAttribute::OFF);
    state->setMode(GL_CULL_FACE, osg::StateAttribute::OFF);
    state->setAttributeAndModes(new osg::BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA));
    state->setAttributeAndModes(new osg::Depth(osg::Depth::LEQUAL, 0.0, 1.0, false));
    state->setRenderBinDetails(20, "RenderBin");
    return state;
}

}  // namespace kinema
