#pragma once

#include <views/figuregeometry.h>

#include <osg/BoundingBox>
#include <osg/Camera>
#include <osg/Geode>
#include <osg/Geometry>
#include <osg/Group>
#include <osg/MatrixTransform>
#include <osg/ref_ptr>

#include <memory>
#include <optional>
#include <span>
#include <vector>

namespace kinema {

// The scene graph of ControlSpaceView: one node's control space drawn in its
// own coordinates (scene = control space; a 2D node lies on z = 0), and an
// inset camera in a corner of the viewport with the character posed at the
// cursor.
//
// The control space is a diagram, not a world: depth testing is off and the
// parts are drawn in a fixed order (grid, paths, target figures, markers,
// highlights, cursor), so a marker is never hidden behind a path and a 2D
// space at z = 0 does not z-fight. Markers, keys and the cursor keep their
// size on screen (points, and a cross scaled by setPixelSize).
//
// Everything a drag touches is updated in place (vertex arrays marked dirty,
// the cursor's transform); geometry is rebuilt only when a count changes.
class ControlSpaceScene {
public:
    enum class MarkerKind : unsigned char { Own, Child, Branch };

    ControlSpaceScene();
    ~ControlSpaceScene();
    ControlSpaceScene(const ControlSpaceScene&) = delete;
    ControlSpaceScene& operator=(const ControlSpaceScene&) = delete;

    // The control space and the inset, both children of the viewport's root.
    osg::Group* space() const { return m_space.get(); }
    osg::Camera* inset() const { return m_inset.get(); }

    // Nothing shown (no node).
    void clear();

    void setMarkers(std::span<const osg::Vec3> positions, std::span<const MarkerKind> kinds);
    int markerCount() const { return int(m_markerKinds.size()); }
    osg::Vec3 marker(int index) const;
    // -1 for none.
    void setHighlights(int selected, int hovered);
    void setGhost(const std::optional<osg::Vec3>& at);

    void setCursor(const osg::Vec3& at);
    osg::Vec3 cursor() const { return m_cursorAt; }
    void setCursorVisible(bool visible);
    // The main path (samples of its spline) and its keys; branch paths, one
    // colour each (branchColour).
    void setMainPath(std::span<const osg::Vec3> samples, std::span<const osg::Vec3> keys);
    void setBranchPaths(const std::vector<std::vector<osg::Vec3>>& paths);
    int branchPathCount() const { return int(m_branches->getNumDrawables()); }
    static osg::Vec4 branchColour(int index);
    // The path that plays, drawn wide under the others in `colour`; the
    // selected frames of it over everything but the markers, and the edited
    // frame as a dot (empty spans and no frame hide them).
    void setPlayedPath(std::span<const osg::Vec3> samples, const osg::Vec4& colour);
    void setRange(std::span<const osg::Vec3> samples, const std::optional<osg::Vec3>& editedFrame);
    int rangeVertexCount() const { return m_rangeVertices; }
    static osg::Vec4 mainPathColour();
    // A grid of the space: on z = 0 around `box` (2D and 3D alike: the 3D
    // floor gives the orbit a ground).
    void setGrid(const osg::BoundingBox& box);

    // Scene units per logical pixel at the space's depth, and the screen's
    // right, up and towards-the-viewer directions: the cursor cross and the
    // target figures keep their size on screen and face the viewer.
    void setView(float unitsPerPixel, const osg::Vec3& right, const osg::Vec3& up, const osg::Vec3& towards);

    // --- figures ---
    // The skeleton whose figures are drawn (nullptr: none).
    void setSkeleton(const Skeleton* skeleton);
    const figure::FigureTopology& topology() const { return m_topology; }
    // The character at the cursor, in figure scene space (Z up, about 1.7 tall).
    void setCharacter(std::span<const osg::Vec3> points);
    std::span<const osg::Vec3> characterPoints() const { return m_characterPoints; }
    // Small figures of target poses standing on their markers, in figure
    // scene space (placed in place, facing -Y); empty hides them.
    void setTargetFigures(std::vector<std::vector<osg::Vec3>> figures, std::vector<osg::Vec3> anchors);
    int targetFigureCount() const { return int(m_targetFigures.size()); }
    // One larger figure (the hovered target's); empty hides it.
    void setHoverFigure(std::span<const osg::Vec3> points, const osg::Vec3& anchor);
    bool hoverFigureShown() const { return !m_hoverPoints.empty(); }

    // The inset's viewport, device pixels (origin bottom-left).
    void setInsetViewport(int x, int y, int width, int height);

    // Counters for tests and benches.
    int markerRebuilds() const { return m_markerRebuilds; }
    int markerUpdates() const { return m_markerUpdates; }

private:
    void buildCursor();
    void buildInset();
    void placeTargetFigures();
    void placeHoverFigure();
    void mapFigure(std::span<const osg::Vec3> points, const osg::Vec3& anchor, float scale,
                   std::vector<osg::Vec3>& out) const;

    osg::ref_ptr<osg::Group> m_space;
    osg::ref_ptr<osg::Geode> m_grid;
    osg::ref_ptr<osg::Geode> m_paths;
    osg::ref_ptr<osg::Geode> m_branches;
    osg::ref_ptr<osg::Geode> m_played;
    osg::ref_ptr<osg::Geode> m_range;
    int m_rangeVertices = 0;
    osg::ref_ptr<osg::Geode> m_markers;
    osg::ref_ptr<osg::Geode> m_highlights;
    osg::ref_ptr<osg::Geode> m_hoverRing;
    osg::ref_ptr<osg::Geode> m_ghost;
    osg::ref_ptr<osg::MatrixTransform> m_cursor;
    osg::ref_ptr<osg::Group> m_targetFigureGroup;
    osg::ref_ptr<osg::Geode> m_hoverFigure;
    osg::ref_ptr<osg::Camera> m_inset;
    osg::ref_ptr<osg::Geode> m_character;
    osg::ref_ptr<osg::StateSet> m_thumbnailState;

    osg::ref_ptr<osg::Vec3Array> m_markerVertices;
    osg::ref_ptr<osg::Vec4Array> m_markerColours;
    std::vector<MarkerKind> m_markerKinds;
    int m_selected = -1, m_hovered = -1;
    osg::Vec3 m_cursorAt;
    bool m_cursorVisible = false;

    float m_unitsPerPixel = 0.01f;
    osg::Vec3 m_right{1, 0, 0}, m_up{0, 1, 0}, m_towards{0, 0, 1};

    bool m_hasSkeleton = false;
    figure::FigureTopology m_topology;
    std::vector<osg::Vec3> m_characterPoints;
    std::vector<std::vector<osg::Vec3>> m_targetFigures;
    std::vector<osg::Vec3> m_targetAnchors;
    std::unique_ptr<figure::FigureBatch> m_targetBatch;
    std::vector<osg::Vec3> m_hoverPoints;
    osg::Vec3 m_hoverAnchor;
    std::vector<osg::Vec3> m_scratch;

    int m_markerRebuilds = 0;
    int m_markerUpdates = 0;
};

}  // namespace kinema
