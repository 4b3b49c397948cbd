#include "treedialogs.h"

#include "application.h"
#include "documentcontroller.h"
#include "treebuild.h"
#include "treefiles.h"

#include <analysis/keyposeextractor.h>
#include <document/document.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>

namespace kinema {

namespace {

int depthOf(const SpatialPoseTree& tree, PoseTreeNodeId id)
{
    int depth = 0;
    for (const PoseTreeNode* n = tree.node(id); n && n->parent != kNoPoseTreeNode; n = tree.node(n->parent))
        ++depth;
    return depth;
}

QComboBox* comboNamed(QWidget* parent, const char* name)
{
    auto* combo = new QComboBox(parent);
    combo->setObjectName(QLatin1String(name));
    return combo;
}

}  // namespace

// ---------------------------------------------------------------- TreeBuildDialog

TreeBuildDialog::TreeBuildDialog(Application& application, QWidget* parent)
    : QDialog(parent), m_app(application), m_form(new QFormLayout), m_clip(comboNamed(this, "clipCombo")),
      m_tree(comboNamed(this, "treeCombo")), m_parent(comboNamed(this, "parentCombo")), m_status(new QLabel(this)),
      m_buttons(new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this))
{
    const Document& document = m_app.document();
    for (ClipId id : document.clipIds())
        m_clip->addItem(document.clip(id)->name, id);
    m_clip->setCurrentIndex(std::max(0, m_clip->findData(document.selection().clip())));
    fillTrees();
    fillParents();
    m_form->addRow(tr("&Clip:"), m_clip);
    m_form->addRow(tr("&Tree:"), m_tree);
    m_form->addRow(tr("&Parent node:"), m_parent);
    connect(m_clip, &QComboBox::currentIndexChanged, this, [this] {
        clipChanged();
        updateState();
    });
    connect(m_tree, &QComboBox::currentIndexChanged, this, [this] {
        fillParents();
        updateState();
    });
}

void TreeBuildDialog::finishLayout(const QString& okText)
{
    m_status->setObjectName(QStringLiteral("statusLabel"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_buttons->setObjectName(QStringLiteral("buttonBox"));
    m_buttons->button(QDialogButtonBox::Ok)->setText(okText);
    connect(m_buttons, &QDialogButtonBox::accepted, this, &TreeBuildDialog::accept);
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(m_form);
    layout->addWidget(m_status);
    layout->addWidget(m_buttons);
    clipChanged();
    updateState();
}

void TreeBuildDialog::fillTrees()
{
    const Document& document = m_app.document();
    const std::vector<PoseTreeId> trees = document.treeIds();
    for (PoseTreeId id : trees) {
        const QString& name = document.tree(id)->name;
        // Two trees of one clip share a name; their ids tell them apart.
        const bool shared =
            std::count_if(trees.begin(), trees.end(), [&](PoseTreeId t) { return document.tree(t)->name == name; }) > 1;
        m_tree->addItem(shared ? tr("%1 (tree %2)").arg(name).arg(id) : name, id);
    }
    m_tree->addItem(tr("New tree of the clip's skeleton"), kNoPoseTree);
    const PoseTreeId selected = document.selection().tree();
    m_tree->setCurrentIndex(document.tree(selected) ? m_tree->findData(selected) : 0);
}

void TreeBuildDialog::fillParents()
{
    m_parent->clear();
    const DocumentTree* entry = m_app.document().tree(tree());
    if (!entry || entry->tree.root() == kNoPoseTreeNode) {
        m_parent->addItem(tr("None: the node becomes the tree's root"), kNoPoseTreeNode);
        m_parent->setEnabled(false);
        return;
    }
    m_parent->setEnabled(true);
    for (PoseTreeNodeId id : entry->tree.nodeIds())
        m_parent->addItem(QString(depthOf(entry->tree, id) * 2, QLatin1Char(' ')) +
                              QString::fromStdString(entry->tree.node(id)->name),
                          id);
    const PoseTreeNodeId selected = m_app.document().selection().node();
    const int index = m_app.document().selection().tree() == tree() ? m_parent->findData(selected) : -1;
    m_parent->setCurrentIndex(std::max(0, index));
}

ClipId TreeBuildDialog::clip() const
{
    return m_clip->currentIndex() < 0 ? kNoClip : m_clip->currentData().value<ClipId>();
}

PoseTreeId TreeBuildDialog::tree() const
{
    return m_tree->currentData().value<PoseTreeId>();
}

PoseTreeNodeId TreeBuildDialog::parentNode() const
{
    return m_parent->currentIndex() < 0 ? kNoPoseTreeNode : m_parent->currentData().value<PoseTreeNodeId>();
}

const Clip* TreeBuildDialog::currentClip() const
{
    return m_app.document().clip(clip());
}

void TreeBuildDialog::updateState()
{
    const QString refusal = TreeBuild::refusal(m_app.document(), tree(), clip());
    m_status->setText(refusal);
    m_buttons->button(QDialogButtonBox::Ok)->setEnabled(refusal.isEmpty());
}

void TreeBuildDialog::accept()
{
    QJsonObject op = operation();
    if (parentNode() != kNoPoseTreeNode)
        op[QStringLiteral("parent")] = parentNode();
    m_status->setText(QString());
    m_buttons->setEnabled(false);
    const TreeBuild::Result result = TreeBuild(m_app.document(), this).run(tree(), clip(), op, progressLabel());
    m_buttons->setEnabled(true);
    if (!result.ok) {
        m_status->setText(result.message);
        return;
    }
    if (result.newTree)
        m_app.files().trees().showTreeDocks();
    QDialog::accept();
}

// ---------------------------------------------------------------- EmbedClipDialog

EmbedClipDialog::EmbedClipDialog(Application& application, QWidget* parent)
    : TreeBuildDialog(application, parent), m_from(new QSpinBox(this)), m_to(new QSpinBox(this)),
      m_layout(comboNamed(this, "layoutCombo")), m_joint(comboNamed(this, "jointCombo")), m_info(new QLabel(this))
{
    setObjectName(QStringLiteral("embedClipDialog"));
    setWindowTitle(tr("Embed Clip in Tree"));
    m_from->setObjectName(QStringLiteral("fromSpin"));
    m_to->setObjectName(QStringLiteral("toSpin"));
    m_info->setObjectName(QStringLiteral("frameInfoLabel"));
    auto* frames = new QHBoxLayout;
    frames->addWidget(m_from);
    frames->addWidget(new QLabel(tr("to"), this));
    frames->addWidget(m_to);
    frames->addStretch();
    // A row of two spin boxes has no buddy of its own: the mnemonic goes to "from".
    auto* framesLabel = new QLabel(tr("&Frames:"), this);
    framesLabel->setBuddy(m_from);
    form()->addRow(framesLabel, frames);
    form()->addRow(QString(), m_info);
    m_layout->addItem(tr("PCA of the poses, 2D"), QStringLiteral("pca2"));
    m_layout->addItem(tr("PCA of the poses, 3D"), QStringLiteral("pca3"));
    m_layout->addItem(tr("Path of a joint, 3D"), QStringLiteral("joint"));
    form()->addRow(tr("&Layout:"), m_layout);
    form()->addRow(tr("&Joint:"), m_joint);
    connect(m_layout, &QComboBox::currentIndexChanged, this,
            [this] { m_joint->setEnabled(m_layout->currentData().toString() == QLatin1String("joint")); });
    m_joint->setEnabled(false);
    connect(m_from, &QSpinBox::valueChanged, this, [this](int from) {
        m_to->setMinimum(from);
        updateFrameInfo();
    });
    connect(m_to, &QSpinBox::valueChanged, this, &EmbedClipDialog::updateFrameInfo);
    finishLayout(tr("&Embed"));
}

void EmbedClipDialog::clipChanged()
{
    const Clip* c = currentClip();
    const int last = c ? std::max(0, c->motion.frameCount() - 1) : 0;
    m_from->setRange(0, last);
    m_from->setValue(0);
    m_to->setRange(0, last);
    m_to->setValue(last);
    m_joint->clear();
    if (c)
        for (int j = 0; j < c->motion.jointCount(); ++j)
            m_joint->addItem(QString::fromStdString(c->motion.skeleton().joint(j).name));
    updateFrameInfo();
}

void EmbedClipDialog::updateFrameInfo()
{
    m_info->setText(tr("%n frame(s) as the node's targets, played in time by its cursor path.", nullptr,
                       m_to->value() - m_from->value() + 1));
}

QJsonObject EmbedClipDialog::operation() const
{
    QString layout = m_layout->currentData().toString();
    if (layout == QLatin1String("joint"))
        layout = QStringLiteral("joint:") + m_joint->currentText();
    return QJsonObject{{QStringLiteral("action"), QStringLiteral("embed")},
                       {QStringLiteral("layout"), layout},
                       {QStringLiteral("from"), m_from->value()},
                       {QStringLiteral("to"), m_to->value()}};
}

QString EmbedClipDialog::progressLabel() const
{
    const Clip* c = currentClip();
    return tr("Embedding “%1”…").arg(c ? c->name : QString());
}

// ---------------------------------------------------------------- SpatialKeyframesDialog

SpatialKeyframesDialog::SpatialKeyframesDialog(Application& application, QWidget* parent)
    : TreeBuildDialog(application, parent), m_keys(comboNamed(this, "keysCombo")), m_ratio(new QDoubleSpinBox(this)),
      m_keyCount(new QLabel(this)), m_layout(comboNamed(this, "layoutCombo")),
      m_projection(comboNamed(this, "projectionCombo"))
{
    setObjectName(QStringLiteral("spatialKeyframesDialog"));
    setWindowTitle(tr("Build Spatial Keyframes"));
    m_keys->addItem(tr("Simplify (least rebuild error)"), QStringLiteral("simplify"));
    m_keys->addItem(tr("Features (turning points of the pose)"), QStringLiteral("features"));
    m_keys->addItem(tr("Cluster (a key per group of like poses)"), QStringLiteral("cluster"));
    form()->addRow(tr("&Key poses:"), m_keys);
    m_ratio->setObjectName(QStringLiteral("ratioSpin"));
    m_ratio->setRange(0.1, 100.0);
    m_ratio->setDecimals(1);
    m_ratio->setSingleStep(1.0);
    m_ratio->setValue(10.0);
    m_ratio->setSuffix(tr(" % of the frames"));
    form()->addRow(tr("&Ratio:"), m_ratio);
    m_keyCount->setObjectName(QStringLiteral("keyCountLabel"));
    form()->addRow(QString(), m_keyCount);
    m_layout->addItem(tr("Spiral (capture order, neighbours in time stay close)"), QStringLiteral("spiral"));
    m_layout->addItem(tr("Projection of the key poses"), QStringLiteral("projection"));
    m_layout->addItem(tr("Time line"), QStringLiteral("line"));
    form()->addRow(tr("&Layout:"), m_layout);
    m_projection->addItem(tr("Force-directed"), QStringLiteral("force"));
    m_projection->addItem(tr("MDS"), QStringLiteral("mds"));
    m_projection->addItem(tr("LAMP"), QStringLiteral("lamp"));
    m_projection->addItem(tr("PCA"), QStringLiteral("pca"));
    m_projection->setEnabled(false);
    form()->addRow(tr("Pro&jection:"), m_projection);
    connect(m_layout, &QComboBox::currentIndexChanged, this,
            [this] { m_projection->setEnabled(m_layout->currentData().toString() == QLatin1String("projection")); });
    connect(m_ratio, &QDoubleSpinBox::valueChanged, this, &SpatialKeyframesDialog::updateKeyCount);
    finishLayout(tr("&Build"));
}

void SpatialKeyframesDialog::clipChanged()
{
    updateKeyCount();
}

void SpatialKeyframesDialog::updateKeyCount()
{
    const Clip* c = currentClip();
    const int frames = c ? c->motion.frameCount() : 0;
    // The count the ratio asks for; key poses that are the same pose share a target.
    const int keys = KeyPoseExtractor::countForRatio(frames, m_ratio->value() / 100.0);
    m_keyCount->setText(tr("%1 key poses of %2 frames").arg(keys).arg(frames));
}

QJsonObject SpatialKeyframesDialog::operation() const
{
    const QString layout = m_layout->currentData().toString();
    QJsonObject op{{QStringLiteral("action"), QStringLiteral("keyframe")},
                   {QStringLiteral("keys"), m_keys->currentData().toString()},
                   {QStringLiteral("ratio"), m_ratio->value() / 100.0},
                   {QStringLiteral("layout"), layout}};
    // The technique takes a projection for the projection layout only.
    if (layout == QLatin1String("projection"))
        op[QStringLiteral("projection")] = m_projection->currentData().toString();
    return op;
}

QString SpatialKeyframesDialog::progressLabel() const
{
    const Clip* c = currentClip();
    return tr("Building spatial keyframes of “%1”…").arg(c ? c->name : QString());
}

}  // namespace kinema
