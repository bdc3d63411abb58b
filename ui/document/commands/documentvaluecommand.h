#pragma once
// The shape of most of the studio's edits: one value of the document, from an old value to a
// new one. A subclass names the edit and says how the value is applied; commands with an id()
// merge while one drag or spin makes many small edits (the merged command keeps the first old
// value and the last new one, and vanishes when they are equal).

#include "../studiodocument.h"

#include <QUndoCommand>

#include <concepts>

namespace skinscreen::ui {

template <typename T> class DocumentValueCommand : public QUndoCommand {
public:
    void redo() override { apply(m_to); }
    void undo() override { apply(m_from); }
    int id() const override { return m_mergeId; }
    bool mergeWith(const QUndoCommand* other) override {
        if (other->id() != id() || m_mergeId < 0) return false;
        m_to = static_cast<const DocumentValueCommand*>(other)->m_to;
        setObsolete(same(m_from, m_to));
        return true;
    }

protected:
    DocumentValueCommand(StudioDocument* document, T from, T to, const QString& text, int mergeId = -1)
        : m_document(document), m_from(std::move(from)), m_to(std::move(to)), m_mergeId(mergeId) {
        setText(text);
    }
    virtual void apply(const T& value) = 0;
    /// Whether a merged command changes nothing (types without == never merge to nothing).
    virtual bool same(const T& a, const T& b) const {
        if constexpr (std::equality_comparable<T>)
            return a == b;
        else
            return false;
    }
    StudioDocument* document() const { return m_document; }

private:
    StudioDocument* m_document;
    T m_from, m_to;
    int m_mergeId;
};

/// Merge ids of the commands that merge.
enum CommandId { PlacementCommandId = 1, CoverupAlignCommandId = 2, TryOnPlaceCommandId = 3, AgeingCommandId = 4 };

} // namespace skinscreen::ui
