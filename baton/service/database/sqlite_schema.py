"""The SQLite schema of a compiled grasp database (the paper's Fig. 4 tables, normalised).

Every table is ``STRICT``; record order is kept in an ``ord`` column. Adjacency is stored
once per unordered pair (``workspace_a < workspace_b`` as text); the view
``adjacency_both`` lists it in both directions. Transitions carry their interaction
primitive (pick / place / handoff), checked against the end-effectors' ``movable`` flags
together with the rules a transition must obey (in bulk on write, by a trigger afterwards). ``PRAGMA
application_id`` marks the file as Baton's, ``PRAGMA user_version`` is the schema version.
"""

from __future__ import annotations

SCHEMA_VERSION = 1
APPLICATION_ID = 0x4261746E  # "Batn"

_POSE_COLUMNS = "px REAL NOT NULL, py REAL NOT NULL, pz REAL NOT NULL, qw REAL NOT NULL, qx REAL NOT NULL, qy REAL NOT NULL, qz REAL NOT NULL"

DDL = f"""
CREATE TABLE meta (
    key TEXT PRIMARY KEY,
    value TEXT NOT NULL
) STRICT;

CREATE TABLE objects (
    id TEXT PRIMARY KEY,
    ord INTEGER NOT NULL UNIQUE,
    name TEXT,
    shape_type TEXT CHECK (shape_type IN ('cylinder', 'box', 'sphere', 'mesh')),
    radius REAL,
    height REAL,
    size_x REAL,
    size_y REAL,
    size_z REAL,
    mesh_path TEXT,
    CHECK (
        (shape_type IS NULL AND coalesce(radius, height, size_x, size_y, size_z, mesh_path) IS NULL)
        OR (shape_type = 'cylinder' AND coalesce(radius > 0 AND height > 0, 0)
            AND coalesce(size_x, size_y, size_z, mesh_path) IS NULL)
        OR (shape_type = 'box' AND coalesce(size_x > 0 AND size_y > 0 AND size_z > 0, 0)
            AND coalesce(radius, height, mesh_path) IS NULL)
        OR (shape_type = 'sphere' AND coalesce(radius > 0, 0)
            AND coalesce(height, size_x, size_y, size_z, mesh_path) IS NULL)
        OR (shape_type = 'mesh' AND coalesce(mesh_path <> '', 0)
            AND coalesce(radius, height, size_x, size_y, size_z) IS NULL)
    )
) STRICT;

CREATE TABLE end_effectors (
    id TEXT PRIMARY KEY,
    ord INTEGER NOT NULL UNIQUE,
    name TEXT,
    movable INTEGER NOT NULL CHECK (movable IN (0, 1))
) STRICT;

CREATE TABLE workspaces (
    id TEXT PRIMARY KEY,
    ord INTEGER NOT NULL UNIQUE,
    name TEXT,
    z_min REAL,
    z_max REAL,
    CHECK ((z_min IS NULL) = (z_max IS NULL)),
    CHECK (z_min IS NULL OR z_min <= z_max)
) STRICT;

CREATE TABLE workspace_vertices (
    workspace TEXT NOT NULL REFERENCES workspaces (id) ON DELETE CASCADE,
    idx INTEGER NOT NULL CHECK (idx >= 0),
    x REAL NOT NULL,
    y REAL NOT NULL,
    PRIMARY KEY (workspace, idx)
) STRICT, WITHOUT ROWID;

CREATE TABLE reachability (
    end_effector TEXT NOT NULL REFERENCES end_effectors (id) ON DELETE CASCADE,
    workspace TEXT NOT NULL REFERENCES workspaces (id) ON DELETE CASCADE,
    ord INTEGER NOT NULL,
    PRIMARY KEY (end_effector, ord),
    UNIQUE (end_effector, workspace)
) STRICT, WITHOUT ROWID;

CREATE TABLE adjacency (
    workspace_a TEXT NOT NULL REFERENCES workspaces (id) ON DELETE CASCADE,
    workspace_b TEXT NOT NULL REFERENCES workspaces (id) ON DELETE CASCADE,
    PRIMARY KEY (workspace_a, workspace_b),
    CHECK (workspace_a < workspace_b)
) STRICT, WITHOUT ROWID;

CREATE VIEW adjacency_both (workspace, neighbour) AS
    SELECT workspace_a, workspace_b FROM adjacency
    UNION ALL SELECT workspace_b, workspace_a FROM adjacency;

CREATE TABLE grasps (
    id TEXT PRIMARY KEY,
    ord INTEGER NOT NULL UNIQUE,
    object TEXT NOT NULL REFERENCES objects (id) ON DELETE CASCADE,
    end_effector TEXT NOT NULL REFERENCES end_effectors (id) ON DELETE CASCADE,
    name TEXT,
    quality REAL CHECK (quality IS NULL OR (quality > 0 AND quality <= 1)),
    oie_px REAL, oie_py REAL, oie_pz REAL, oie_qw REAL, oie_qx REAL, oie_qy REAL, oie_qz REAL,
    CHECK (
        coalesce(oie_px, oie_py, oie_pz, oie_qw, oie_qx, oie_qy, oie_qz) IS NULL
        OR (oie_px IS NOT NULL AND oie_py IS NOT NULL AND oie_pz IS NOT NULL AND oie_qw IS NOT NULL
            AND oie_qx IS NOT NULL AND oie_qy IS NOT NULL AND oie_qz IS NOT NULL)
    )
) STRICT;
CREATE INDEX grasps_by_object ON grasps (object, end_effector);

CREATE TABLE approach_poses (
    grasp TEXT NOT NULL REFERENCES grasps (id) ON DELETE CASCADE,
    step INTEGER NOT NULL CHECK (step >= 0),
    {_POSE_COLUMNS},
    PRIMARY KEY (grasp, step)
) STRICT, WITHOUT ROWID;

CREATE TABLE hand_closures (
    grasp TEXT NOT NULL REFERENCES grasps (id) ON DELETE CASCADE,
    step INTEGER NOT NULL CHECK (step >= 0),
    value REAL NOT NULL CHECK (value >= 0 AND value <= 1),
    PRIMARY KEY (grasp, step)
) STRICT, WITHOUT ROWID;

CREATE TABLE transitions (
    source TEXT NOT NULL REFERENCES grasps (id) ON DELETE CASCADE,
    target TEXT NOT NULL REFERENCES grasps (id) ON DELETE CASCADE,
    ord INTEGER NOT NULL,
    cost REAL NOT NULL CHECK (cost >= 0),
    primitive TEXT NOT NULL CHECK (primitive IN ('pick', 'place', 'handoff')),
    PRIMARY KEY (source, ord),
    UNIQUE (source, target),
    CHECK (source <> target)
) STRICT, WITHOUT ROWID;


PRAGMA application_id = {APPLICATION_ID};
PRAGMA user_version = {SCHEMA_VERSION};
"""

TRIGGERS = """
CREATE TRIGGER transitions_valid BEFORE INSERT ON transitions
BEGIN
    SELECT RAISE(ABORT, 'transition to or from an unknown grasp')
    WHERE NOT EXISTS (SELECT 1 FROM grasps WHERE id = NEW.source)
        OR NOT EXISTS (SELECT 1 FROM grasps WHERE id = NEW.target);
    SELECT RAISE(ABORT, 'transition joins grasps of different objects')
    WHERE (SELECT object FROM grasps WHERE id = NEW.source)
        IS NOT (SELECT object FROM grasps WHERE id = NEW.target);
    SELECT RAISE(ABORT, 'transition stays within one end-effector')
    WHERE (SELECT end_effector FROM grasps WHERE id = NEW.source)
        = (SELECT end_effector FROM grasps WHERE id = NEW.target);
    SELECT RAISE(ABORT, 'transition primitive does not follow the movable flags (or joins two non-movable end-effectors)')
    WHERE NEW.primitive IS NOT (
        SELECT CASE WHEN a.movable AND b.movable THEN 'handoff'
                    WHEN a.movable THEN 'place'
                    WHEN b.movable THEN 'pick' END
        FROM grasps AS ga JOIN end_effectors AS a ON a.id = ga.end_effector,
             grasps AS gb JOIN end_effectors AS b ON b.id = gb.end_effector
        WHERE ga.id = NEW.source AND gb.id = NEW.target);
END;
"""
"""Guards later edits of ``transitions``; created after the bulk insert, which is checked
as a whole by :data:`TRANSITION_PROBLEMS` instead (twice as fast as a trigger per row)."""

TRANSITION_PROBLEMS = """
SELECT t.source, t.target, CASE
    WHEN ga.object IS NOT gb.object THEN 'joins grasps of different objects'
    WHEN ga.end_effector = gb.end_effector THEN 'stays within one end-effector'
    WHEN t.primitive IS NOT (
        CASE WHEN a.movable AND b.movable THEN 'handoff'
             WHEN a.movable THEN 'place'
             WHEN b.movable THEN 'pick' END)
        THEN 'joins two non-movable end-effectors or has the wrong primitive'
    END AS problem
FROM transitions AS t
    JOIN grasps AS ga ON ga.id = t.source
    JOIN grasps AS gb ON gb.id = t.target
    JOIN end_effectors AS a ON a.id = ga.end_effector
    JOIN end_effectors AS b ON b.id = gb.end_effector
WHERE problem IS NOT NULL
ORDER BY ga.ord, t.ord
LIMIT 10
"""
