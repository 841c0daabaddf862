from baton.schemas.export import DEFAULT_DIR, rendered


def test_committed_json_schemas_are_current():
    expected = rendered()
    on_disk = {p.name: p.read_text(encoding="utf-8") for p in DEFAULT_DIR.glob("*.schema.json")}
    stale = sorted(n for n in expected if on_disk.get(n) != expected[n])
    extra = sorted(set(on_disk) - set(expected))
    assert not stale and not extra, (
        f"schemas/json is stale ({stale or extra}); run `baton schemas export`"
    )
