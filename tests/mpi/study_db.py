"""Study databases compared as issue 17 asks: every table and row, in order, except the timing
columns of the cases and the metadata that may differ between runs (times, thread and rank
counts). Used by mpi_sweep_test.py and the benchmark."""
import sqlite3

# Columns of `cases` that time a run, not its results.
TIMING_COLUMNS = {"seconds", "recorded_at"}
# Metadata that differs between two runs of one study: when, and on how many threads and ranks.
RUN_METADATA = {"created_at", "last_run_started_at", "last_run_finished_at", "last_run_threads",
                "last_run_ranks"}


def connect(path):
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    con.execute("PRAGMA query_only = 1")
    return con


def contents(path):
    """{table: (schema, columns, rows)} with the timing columns and run metadata left out."""
    con = connect(path)
    try:
        tables = {}
        for name, sql in con.execute(
                "SELECT name, sql FROM sqlite_master WHERE type = 'table' ORDER BY name"):
            columns = [row[1] for row in con.execute(f'PRAGMA table_info("{name}")')]
            keep = [i for i, c in enumerate(columns)
                    if not (name == "cases" and c in TIMING_COLUMNS)]
            rows = []
            for row in con.execute(f'SELECT * FROM "{name}" ORDER BY rowid'):
                if name == "metadata" and row[0] in RUN_METADATA:
                    continue
                rows.append(tuple(row[i] for i in keep))
            tables[name] = (sql, [columns[i] for i in keep], rows)
        return tables
    finally:
        con.close()


def differences(a, b, limit=5):
    """Human-readable differences between two databases' contents (empty when equal)."""
    ca, cb = contents(a), contents(b)
    out = []
    if sorted(ca) != sorted(cb):
        out.append(f"tables {sorted(ca)} vs {sorted(cb)}")
    for name in sorted(set(ca) & set(cb)):
        sa, cola, ra = ca[name]
        sb, colb, rb = cb[name]
        if sa != sb:
            out.append(f"{name}: schema differs")
        if len(ra) != len(rb):
            out.append(f"{name}: {len(ra)} rows vs {len(rb)}")
        shown = 0
        for i, (x, y) in enumerate(zip(ra, rb)):
            if x != y and shown < limit:
                out.append(f"{name} row {i}: {x} vs {y}")
                shown += 1
    return out


def case_indices(path):
    con = connect(path)
    try:
        return [r[0] for r in con.execute("SELECT case_index FROM cases ORDER BY rowid")]
    finally:
        con.close()


def metadata(path):
    con = connect(path)
    try:
        return dict(con.execute("SELECT key, value FROM metadata"))
    finally:
        con.close()


def row_count(path):
    try:
        con = sqlite3.connect(f"file:{path}?mode=ro", uri=True, timeout=1)
        try:
            return con.execute("SELECT COUNT(*) FROM cases").fetchone()[0]
        finally:
            con.close()
    except sqlite3.Error:
        return 0
