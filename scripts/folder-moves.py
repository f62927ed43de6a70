#!/usr/bin/env python3
"""The folder layout: old path -> new path. `moves.py mv` git-mvs what still sits at an old path;
`moves.py rewrite` rewrites every reference (includes, CMake, scripts, docs) in tracked files."""
import os, re, subprocess, sys
M = {}
def mv(folder_from, names, folder_to):
    for n in names:
        M[f"{folder_from}/{n}"] = f"{folder_to}/{n}"
S = "server"
mv(S, ["http_exports.cpp","http_exports.hpp","http_problem.cpp","http_problem.hpp","http_server.cpp","http_server.hpp",
       "http_service.cpp","http_service.hpp","openapi_document.cpp","openapi_document.hpp","metrics.cpp","metrics.hpp",
       "server_options.cpp","server_options.hpp","stored_result_document.cpp","stored_result_document.hpp"], "server/http")
mv(S, ["job_store.hpp","job_record.cpp","result_cache.hpp","cache_key.cpp","stored_checksum.cpp","stored_checksum.hpp",
       "store_factory.cpp"], "server/store")
mv(S, ["sqlite_database.cpp","sqlite_database.hpp","sqlite_job_store.cpp","sqlite_job_store.hpp","sqlite_result_cache.cpp",
       "sqlite_result_cache.hpp","database_lock.cpp","database_lock.hpp"], "server/store/sqlite")
mv(S, ["pg_connection.cpp","pg_connection.hpp","pg_job_store.cpp","pg_job_store.hpp","pg_result_cache.cpp","pg_result_cache.hpp"],
   "server/store/postgresql")
mv(S, ["worker_main.cpp","worker_main.hpp","worker_pool.cpp","worker_pool.hpp","worker_problems.cpp","worker_problems.hpp",
       "worker_process.cpp","worker_process.hpp","worker_protocol.cpp","worker_protocol.hpp"], "server/worker")
M["server/aeroresp_server_main.cpp"] = "apps/aeroresp_server_main.cpp"
M["api/aeroresp_cli.cpp"] = "apps/aeroresp_cli.cpp"
A = "api"
mv(A, ["job_kinds.cpp","job_kinds.hpp","job_runner.cpp","job_runner.hpp","job_cost.cpp","job_cost.hpp","job_context.hpp",
       "cached_kernels.cpp","cached_kernels.hpp","result_warnings.cpp","result_warnings.hpp"], "api/jobs")
mv(A, ["utf8_text.cpp","utf8_text.hpp","problem.cpp","problem.hpp","problem_types.cpp","problem_types.hpp","schema_validation.cpp","schema_validation.hpp"],
   "api/validation")
mv(A, ["vehicle_json.cpp","vehicle_json.hpp","wind_json.cpp","wind_json.hpp","wind_text.cpp","wind_text.hpp",
       "wind_profile_set.cpp","wind_profile_set.hpp","field_reader.cpp","field_reader.hpp","json_reader.cpp","json_reader.hpp",
       "extremes_json.cpp","extremes_json.hpp","surface_catalog.cpp","surface_catalog.hpp"],
   "api/inputs")
mv(A, ["csv_export.cpp","csv_export.hpp","csv_writer.cpp","csv_writer.hpp","json_writer.hpp","catalog_listing.cpp",
       "catalog_listing.hpp"], "api/outputs")
mv("api/plots", ["plot_catalog.cpp","plot_catalog.hpp","plot_info.hpp","plot_labels.cpp","plot_labels.hpp","svg_plot.cpp",
                 "svg_plot.hpp"], "api/outputs/plots")
M["api/command_line.cpp"] = "api/process/command_line.cpp"
M["api/command_line.hpp"] = "api/process/command_line.hpp"
M["api/allocator.cpp"] = "api/process/freed_memory_reuse.cpp"
M["api/allocator.hpp"] = "api/process/freed_memory_reuse.hpp"
mv("core/flutter", ["mach_box_grid.cpp","mach_box_grid.hpp","mach_box_influence.cpp","mach_box_influence.hpp",
                    "mach_box_lifting_surface.cpp","mach_box_lifting_surface.hpp"], "core/lifting_surface")
mv("core/response", ["real_fft.cpp","real_fft.hpp"], "core/numerics")
mv("core/flutter", [f"{n}.{e}" for n in ["incompressible_aerodynamics","supersonic_oscillating_airfoil","piston_theory",
    "theodorsen_function","theodorsen_flap","flap_coefficients","oscillatory_coefficients","lifting_surface_aerodynamics",
    "tabulated_aerodynamics"] for e in ("cpp","hpp")], "core/unsteady_aero")
mv("tests/core/flutter", ["mach_box_lifting_surface_test.cpp"], "tests/core/lifting_surface")
mv("tests/core/flutter", ["flap_coefficients_test.cpp","lifting_surface_aerodynamics_test.cpp","oscillatory_coefficients_test.cpp",
    "tabulated_aerodynamics_test.cpp","theodorsen_function_test.cpp"], "tests/core/unsteady_aero")
mv("tests/core/response", ["real_fft_test.cpp"], "tests/core/numerics")
# tests mirror the tree
T = "tests/server"
mv(T, ["http_catalog_listing_test.cpp","http_edge_test.cpp","http_exports_test.cpp","http_features_test.cpp","http_fixture.hpp",
       "http_input_errors_test.cpp","http_plot_routes_test.cpp","http_service_test.cpp","http_sharded_jobs_test.cpp",
       "openapi_document_test.cpp","openapi_kinds_test.cpp","result_warnings_http_test.cpp","server_options_test.cpp"],
   "tests/server/http")
mv(T, ["job_store_test.cpp","result_cache_test.cpp","store_test_support.hpp"], "tests/server/store")
mv(T, ["pg_job_store_test.cpp"], "tests/server/store/postgresql")
mv(T, ["worker_pool_test.cpp"], "tests/server/worker")
mv("tests/api", ["cached_kernels_test.cpp","job_cost_test.cpp","job_kinds_test.cpp","job_runner_test.cpp"], "tests/api/jobs")
mv("tests/api", ["schema_validation_test.cpp","utf8_text_test.cpp"], "tests/api/validation")
mv("tests/api", ["field_reader_test.cpp","json_reader_test.cpp","surface_catalog_test.cpp",
                 "wind_formats_test.cpp","wind_json_test.cpp","lazy_catalog_test.cpp","catalog_test.cpp"], "tests/api/inputs")
mv("tests/api", ["csv_export_test.cpp"], "tests/api/outputs")
mv("tests/api", ["field_ranges_test.cpp"], "tests/api/inputs")
mv("tests/api/plots", ["plot_readability_test.cpp","plots_test.cpp","xml_testing.hpp"], "tests/api/outputs/plots")
mv("tests/api", ["command_line_test.cpp"], "tests/api/process")

M2 = {"api/inputs/utf8_text.cpp":"api/validation/utf8_text.cpp","api/inputs/utf8_text.hpp":"api/validation/utf8_text.hpp","tests/api/inputs/utf8_text_test.cpp":"tests/api/validation/utf8_text_test.cpp"}
M.update(M2)
def tracked():
    out = subprocess.run(["git","ls-files","-z"], capture_output=True, check=True).stdout.decode()
    return [p for p in out.split("\0") if p]

def do_mv():
    files = set(tracked())
    for old, new in M.items():
        if old in files and not os.path.exists(new):
            os.makedirs(os.path.dirname(new), exist_ok=True)
            subprocess.run(["git","mv",old,new], check=True)

# longest keys first so that a path is never rewritten through a shorter one
KEYS = sorted(M, key=len, reverse=True)
PAT = re.compile(r"(?<![A-Za-z0-9_.\-])(" + "|".join(re.escape(k) for k in KEYS) + r")(?![A-Za-z0-9_])")
def do_rewrite(paths=None):
    changed = 0
    for p in paths or tracked():
        if p.startswith(("api/catalog/","api/examples/","tests/regression/cases/","dashboard/vendor/")) or p.endswith(("package-lock.json",".svg",".png")):
            continue
        try:
            s = open(p, encoding="utf-8").read()
        except (UnicodeDecodeError, IsADirectoryError, FileNotFoundError):
            continue
        t = PAT.sub(lambda m: M[m.group(1)], s)
        if t != s:
            open(p, "w", encoding="utf-8").write(t); changed += 1
    print(f"rewrote references in {changed} files")

if __name__ == "__main__":
    if sys.argv[1] == "mv": do_mv()
    elif sys.argv[1] == "rewrite": do_rewrite(sys.argv[2:] or None)
    elif sys.argv[1] == "stale":  # old paths still present
        for p in tracked():
            if p in M: print(p)
