-- The roles of a FlutterLab server database (docs/database.md, "Roles"). Run once, as the
-- database's owner, after `flutterlab db init`:
--     psql "host=lab-server dbname=flutterlab" -v ON_ERROR_STOP=1 -f db/postgresql-roles.sql
-- then give each person their role, e.g.
--     CREATE ROLE ana LOGIN IN ROLE flutterlab_operator;   -- the tunnel PC's operator
--     CREATE ROLE bo LOGIN IN ROLE flutterlab_analyst;     -- an analyst
--     GRANT flutterlab_admin TO cy;                         -- the lab's database admin
-- (passwords: ALTER ROLE ana PASSWORD ...; clients give them through ~/.pgpass).
CREATE ROLE flutterlab_operator NOLOGIN;
CREATE ROLE flutterlab_analyst NOLOGIN;
CREATE ROLE flutterlab_admin NOLOGIN;

-- Everyone reads everything.
GRANT USAGE ON SCHEMA public TO flutterlab_operator, flutterlab_analyst, flutterlab_admin;
GRANT SELECT ON ALL TABLES IN SCHEMA public
  TO flutterlab_operator, flutterlab_analyst, flutterlab_admin;
GRANT USAGE ON ALL SEQUENCES IN SCHEMA public
  TO flutterlab_operator, flutterlab_analyst, flutterlab_admin;

-- The operator logs runs and tests: series, runs and their time histories and identified modes,
-- static and vibration tests, gauges, metadata and the prediction cache. Not calibrations,
-- materials or specimens.
GRANT INSERT, UPDATE, DELETE ON test_series, runs, time_histories, time_history_chunks,
  run_identifications, run_modes, static_tests, static_points, vibration_tests, vibration_modes,
  node_line_points, vibration_mode_points, strain_gauges, metadata, predictions
  TO flutterlab_operator;

-- The analyst reads everything and writes only a series' model options (the trigger below
-- refuses any other change of a series by an analyst) and the prediction cache.
GRANT UPDATE ON test_series TO flutterlab_analyst;
GRANT INSERT, UPDATE, DELETE ON predictions TO flutterlab_analyst;

-- The admin: everything, the schema steps (db migrate) and the calibrations.
GRANT ALL ON ALL TABLES IN SCHEMA public TO flutterlab_admin;
GRANT ALL ON ALL SEQUENCES IN SCHEMA public TO flutterlab_admin;
GRANT CREATE ON SCHEMA public TO flutterlab_admin;
GRANT flutterlab_operator TO flutterlab_admin;

CREATE FUNCTION flutterlab_analyst_model_options_only() RETURNS trigger LANGUAGE plpgsql AS $$
BEGIN
  IF NOT pg_has_role(current_user, 'flutterlab_operator', 'USAGE')
     AND (NEW.name, NEW.specimen_id, NEW.kind, NEW.tunnel, NEW.date, NEW.operator, NEW.notes,
          NEW.simulated)
         IS DISTINCT FROM
         (OLD.name, OLD.specimen_id, OLD.kind, OLD.tunnel, OLD.date, OLD.operator, OLD.notes,
          OLD.simulated) THEN
    RAISE EXCEPTION 'permission denied for a change of series % other than its model options',
      OLD.name USING ERRCODE = 'insufficient_privilege';
  END IF;
  RETURN NEW;
END $$;
CREATE TRIGGER test_series_analyst_model_options_only BEFORE UPDATE ON test_series
  FOR EACH ROW EXECUTE FUNCTION flutterlab_analyst_model_options_only();
