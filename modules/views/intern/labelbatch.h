#pragma once

#include <osg/BoundingBox>
#include <osg/Geometry>
#include <osg/StateSet>
#include <osg/Texture2D>
#include <osg/ref_ptr>

#include <vector>

namespace kinema {

// Numbers drawn from a texture atlas: the ten digits and a rounded icon
// background, rendered once with QPainter. One atlas per view.
struct DigitAtlas {
    osg::ref_ptr<osg::Texture2D> texture;
    float advance = 0.7f;  // a digit's advance as a fraction of its cell width
    static DigitAtlas create();
};

// Many camera-facing number labels in one Geometry (a prototype measured one
// osgText per label at 12-20 µs each, 500 labels the whole frame budget).
// Every corner vertex sits at its label's anchor; the vertex shader of
// labelState() moves it by a view-space offset (texture unit 1), so labels
// always face the camera and keep their world size without per-frame CPU
// work. Vertices: for each label its background quads (if any) then its
// digit quads.
class LabelBatch {
public:
    struct Style {
        osg::Vec4 background{0.22f, 0.23f, 0.26f, 0.92f};
        osg::Vec4 text{0.92f, 0.93f, 0.95f, 1.0f};
        bool withBackground = true;
    };

    explicit LabelBatch(const DigitAtlas& atlas);

    // Adds a label of `number` (>= 0) `height` scene units tall; returns its slot.
    int add(const osg::Vec3& anchor, int number, float height, const Style& style);
    void setStyle(int slot, const Style& style);
    int size() const { return int(m_labels.size()); }
    // Half width and height of a label, in scene units (its view-space extent).
    osg::Vec2 halfExtent(int slot) const;
    // The same for a label not added yet.
    osg::Vec2 measure(int number, float height) const;
    osg::Vec3 anchor(int slot) const;

    osg::Geometry* geometry() const { return m_geometry.get(); }

private:
    struct Label {
        osg::Vec3 anchor;
        osg::Vec2 half;
        unsigned first = 0;
        int backgroundQuads = 0;
        int digitQuads = 0;
    };
    void addQuad(const osg::Vec3& anchor, float x0, float y0, float x1, float y1, int cell, const osg::Vec4& colour);

    const DigitAtlas& m_atlas;
    std::vector<Label> m_labels;
    osg::ref_ptr<osg::Geometry> m_geometry;
    osg::ref_ptr<osg::Vec3Array> m_vertices;
    osg::ref_ptr<osg::Vec2Array> m_uv;
    osg::ref_ptr<osg::Vec3Array> m_offsets;
    osg::ref_ptr<osg::Vec4Array> m_colours;
    osg::ref_ptr<osg::DrawArrays> m_quads;
    osg::BoundingBox m_bound;
};

// Textured, blended, no depth writes, drawn after the opaque figures; one per
// view, shared by every LabelBatch using `atlas`.
osg::ref_ptr<osg::StateSet> labelState(const DigitAtlas& atlas);

}  // namespace kinema
