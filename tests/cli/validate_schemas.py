#!/usr/bin/python3
"""Validates the JSON summaries NAME.N.json in a folder against SCHEMAS/NAME.schema.json (JSON Schema draft
2020-12) with python3-jsonschema. Fails when a summary does not validate, has no schema, or a schema in the folder
is never used. Usage: validate_schemas.py SCHEMA_DIR SUMMARY_DIR [--infer]  (--infer prints a draft schema for each
name from its summaries; --write writes them to SCHEMA_DIR: the committed schemas were drafted so from the tool's
real output, then read and edited by hand)."""
import json
import pathlib
import sys


def infer(values):
    """A draft schema covering every value given (types, keys present in all of them required)."""
    kinds = set()
    for v in values:
        if isinstance(v, bool):
            kinds.add("boolean")
        elif isinstance(v, int):
            kinds.add("integer")
        elif isinstance(v, float):
            kinds.add("number")
        elif isinstance(v, str):
            kinds.add("string")
        elif v is None:
            kinds.add("null")
        elif isinstance(v, list):
            kinds.add("array")
        else:
            kinds.add("object")
    if kinds == {"integer", "number"}:
        kinds = {"number"}
    if "number" in kinds or ("string" in kinds and all(v in ("inf", "-inf", "nan") for v in values if isinstance(v, str))
                             and kinds - {"string", "null"} <= {"number", "integer"} and kinds & {"number", "integer"}):
        # json_number: a real number, or "inf" / "-inf" / "nan" where JSON has none.
        ref = {"$ref": "#/$defs/real"}
        return ref if "null" not in kinds else {"anyOf": [ref, {"type": "null"}]}
    out = {"type": sorted(kinds)[0] if len(kinds) == 1 else sorted(kinds)}
    objects = [v for v in values if isinstance(v, dict)]
    if objects:
        keys = sorted({k for o in objects for k in o})
        out["properties"] = {k: infer([o[k] for o in objects if k in o]) for k in keys}
        out["required"] = [k for k in keys if all(k in o for o in objects)]
        out["additionalProperties"] = False
    arrays = [x for v in values if isinstance(v, list) for x in v]
    if arrays:
        out["items"] = infer(arrays)
    return out


def main():
    schema_dir, summary_dir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
    summaries = {}
    for path in sorted(summary_dir.glob("*.json")):
        name = path.name.split(".")[0]
        text = path.read_text()
        try:
            summaries.setdefault(name, []).append((path.name, json.loads(text)))
        except json.JSONDecodeError as e:
            print(f"{path.name}: not JSON ({e}): {text[:200]!r}")
            return 1
    if "--infer" in sys.argv or "--write" in sys.argv:
        for name, items in summaries.items():
            schema = {"$schema": "https://json-schema.org/draft/2020-12/schema", "title": name}
            schema.update(infer([v for _, v in items]))
            schema["$defs"] = {"real": {"anyOf": [{"type": "number"}, {"enum": ["inf", "-inf", "nan"]}],
                                        "description": "a number; JSON has no infinity or NaN, so those are strings"}}
            command = "cairn " + name.replace("choose_k", "choose-k").replace("_", " ")
            schema["description"] = f"The JSON summary that `{command}` prints (docs/cli.md)."
            schema["properties"]["cairn_version"] = {"type": "string", "pattern": "^[0-9]+\\.[0-9]+\\.[0-9]+"}
            order = ["$schema", "title", "description"]
            schema = {k: schema[k] for k in order + [k for k in schema if k not in order]}
            text = json.dumps(schema, indent=2) + "\n"
            if "--write" in sys.argv:
                (schema_dir / f"{name}.schema.json").write_text(text)
            else:
                print(f"== {name}\n{text}")
        return 0
    import jsonschema

    problems = 0
    used = set()
    for name, items in summaries.items():
        schema_path = schema_dir / f"{name}.schema.json"
        if not schema_path.exists():
            print(f"{name}: no schema {schema_path}")
            problems += 1
            continue
        used.add(schema_path.name)
        schema = json.loads(schema_path.read_text())
        jsonschema.Draft202012Validator.check_schema(schema)
        validator = jsonschema.Draft202012Validator(schema)
        for file_name, value in items:
            for error in validator.iter_errors(value):
                where = "/".join(str(p) for p in error.absolute_path) or "(top)"
                print(f"{file_name}: {where}: {error.message}")
                problems += 1
    for path in sorted(schema_dir.glob("*.schema.json")):
        if path.name not in used:
            print(f"{path.name}: no subcommand output was checked against it")
            problems += 1
    checked = sum(len(v) for v in summaries.values())
    print(f"{checked} summaries of {len(summaries)} kinds checked, {problems} problems")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
