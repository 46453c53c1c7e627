"""The reflector map of tcse (Sec. IV) and how it steers the filter (Secs. III-B, VI).

:class:`ReflectorMap` is a map extension of :class:`~..filter.coop_slam.CoopSlamFilter`:
after each team update, mature CVTs found reflectors, which are associated with CVTs by BP
(eqs. 17-22); the reflecting elements of the step's paths train each reflector's plane by
FTRL (eqs. 29-30); edges are re-estimated (eqs. 31-32); reliable reflectors steer their
CVTs' particles (eqs. 23-24, :mod:`.sampling`). It is also the filter's VT view
(:meth:`ReflectorMap.vt_moments`): vehicles see a reliable reflector's image point R_l
(eq. 4) for its CVT, fused with the CVT's particle moments (``image_point_fusion``).
"""

from __future__ import annotations

import numpy as np

from ..association import bp_association, most_probable_association
from ..filter.associator import Association
from ..filter.predictor import Prediction
from ..filter.state import CvtMap
from ..particles import weighted_mean
from .config import TcseConfig
from .fusion import ShadowCvts
from .reflectors import Reflector, image_points, learn_many, reflecting_elements, reflective_probabilities
from .mapping_kernels import fuse_isotropic_rows, unique_small, warm_up
from .sampling import image_message_increment, reweight_resample, steer_particles

__all__ = ["MapView", "ReflectorMap", "toa_innovation_excess"]


def toa_innovation_excess(vt: np.ndarray, state: np.ndarray, cov: np.ndarray,
                          toa_m: np.ndarray, antenna_height_m: float, sigma_toa_m: float
                          ) -> tuple[np.ndarray, np.ndarray]:
    """(K,) r^2 - sigma_ToA^2 - g' P g: what the squared ToA innovations of K paths hold beyond
    the measurement noise and the vehicles' own uncertainty, an unbiased sample of the
    variance of the VT along each path (``image_point_variance = "innovation"``).

    Parameters
    ----------
    vt : (K, 3) the VT the paths are predicted from [m]
    state, cov : (K, 3), (K, 3, 3) the vehicles' predicted (x, y, b) moments [m], [m^2]
    toa_m : (K,) measured ToA (as a distance) [m]

    Returns
    -------
    excess (K,) [m^2], and g' P g (K,) [m^2], the vehicles' share of the innovation variance
    """
    d = vt - np.concatenate([state[:, :2], np.full((len(state), 1), antenna_height_m)], axis=1)
    rng_m = np.linalg.norm(d, axis=1)
    g = np.concatenate([-d[:, :2] / np.maximum(rng_m, 1e-9)[:, None],
                        np.ones((len(d), 1))], axis=1)  # d(range + b)/d(x, y, b)
    r = toa_m - rng_m - state[:, 2]
    own = np.einsum("ki,kij,kj->k", g, cov, g)
    return r**2 - sigma_toa_m**2 - own, own


class MapView:
    """The map as the vehicles see it, per CVT row.

    Attributes
    ----------
    reflector : (C,) int, the reflector index of each CVT row (-1: none)
    reliable : (C,) bool, that reflector is reliable (f_D >= 0.5, enough elements)
    images : (C, 3) float [m], its image point R_l where reliable (else 0)
    """

    def __init__(self, reflector: np.ndarray, reliable: np.ndarray, images: np.ndarray) -> None:
        self.reflector, self.reliable, self.images = reflector, reliable, images


class ReflectorMap:
    """Reflectors, their links rho to CVTs, and their feedback to the filter.

    Parameters
    ----------
    config : TcseConfig (its mapping, feedback, initiation and deletion tables)
    stations : (S, 3) float [m], the base stations (``RunInfo.base_stations`` order); a
        reflector is one plane for all of them, and the CVT of base station s linked to it
        has the image of s about the plane (eq. 4)
    p_d : detection probability (eq. 20)
    offset_scale : sigma_d / sigma_theta [m/rad] of the run's noise (FTRL scaling, Table I)
    rng : the estimator's generator (the sampling strategy)
    sigma_toa_m : the run's ToA noise [m] (``image_point_variance = "innovation"``)
    """

    def __init__(self, config: TcseConfig, stations: np.ndarray, p_d: float,
                 offset_scale: float, rng: np.random.Generator, sigma_toa_m: float = 0.2
                 ) -> None:
        self.config, self.p_d, self.rng = config, p_d, rng
        self.sigma_toa_m = sigma_toa_m
        self.stations = np.asarray(stations, dtype=float).reshape(-1, 3)
        self.offset_scale = offset_scale
        self.reflectors: list[Reflector] = []
        self.rho: dict[int, int] = {}  # CVT id -> reflector index (the rho_n of eq. 22)
        self.spawned: set[int] = set()  # CVTs started from a reflector for another station
        self._version = 0  # bumped whenever reflectors, their planes, edges or rho change
        self._view: tuple | None = None  # ((version, CVT ids as bytes), MapView)
        # speed: the (S, L, 3) image points, cached until a plane or the reflector list changes
        self._geometry = 0  # bumped with _version and whenever reflectors are added or merged
        self._images: tuple | None = None  # (geometry, images)
        self._moments: tuple | None = None  # (key, the VT view's means and covariances)
        # sampling_method = "importance": the image-point message each CVT's particles hold,
        # CVT id -> (reflector, R_l (3,), precision, step applied)
        self.messages: dict[int, tuple[int, np.ndarray, float, int]] = {}
        # feedback.cvt_reference = "shadow": every CVT's unsteered Gaussian estimate
        self.shadow = ShadowCvts() if config.feedback.cvt_reference == "shadow" else None
        warm_up()  # the mapping kernels, once per process (not in the first mapped step)

    # -- views -------------------------------------------------------------------------------

    def _changed(self) -> None:
        self._version += 1
        self._geometry += 1

    def images(self) -> np.ndarray:
        """(S, L, 3) float [m]: every base station's image about every reflector (eq. 4);
        cached until a plane or the reflector list changes (do not modify the array)."""
        if self._images is None or self._images[0] != self._geometry:
            self._images = (self._geometry, image_points(self.reflectors, self.stations))
        return self._images[1]

    def cvt_images(self, cvts: CvtMap, rows: np.ndarray, refl: np.ndarray) -> np.ndarray:
        """(K, 3) float [m]: the image points of reflectors ``refl`` (K,) for the base stations
        of CVT rows ``rows`` (K,)."""
        return self.images()[cvts.station[rows], refl]

    def view(self, cvts: CvtMap) -> MapView:
        """Reflector index, reliability and image point of every CVT row (cached until the
        map or the CVT rows change)."""
        key = (self._version, cvts.ids.tobytes())
        if self._view is not None and self._view[0] == key:
            return self._view[1]
        refl = np.array([self.rho.get(c, -1) for c in cvts.ids.tolist()], dtype=np.int64)
        reliable = np.zeros(len(refl), dtype=bool)
        images = np.zeros((len(refl), 3))
        has = refl >= 0
        if self.reflectors and has.any():
            dens = np.array([r.density_factor() for r in self.reflectors])
            count = np.array([r.count for r in self.reflectors])
            reliable[has] = (dens[refl[has]] >= 0.5) & (
                count[refl[has]] >= self.config.mapping.min_elements)
            j = np.flatnonzero(reliable)
            images[j] = self.cvt_images(cvts, j, refl[j])
        view = MapView(refl, reliable, images)
        self._view = (key, view)
        return view

    def vt_moments(self, cvts: CvtMap) -> tuple[np.ndarray, np.ndarray]:
        """The VT view of tcse (Sec. VI): a reliable reflector's image point R_l (eq. 4) for its
        CVT; a plane learned from thousands of reflecting elements locates the VT better than
        the CVT's particle cloud once it has forgotten the CVT's early estimates."""
        mean, cov = cvts.mean, cvts.cov
        if not self.rho:
            return mean, cov
        fb = self.config.feedback
        # cached until the map, the CVT moments, the misfits or the options change
        key = (self._version, cvts.version, fb,
               np.array([(r.misfit_m2, r.innovation_m2) for r in self.reflectors]).tobytes(),
               self.shadow.version if self.shadow is not None else None)
        if self._moments is not None and self._moments[0] == key:
            return self._moments[1]
        view = self.view(cvts)
        if view.reliable.any():
            mean, cov = mean.copy(), cov.copy()
            j = np.flatnonzero(view.reliable)
            var = np.full(j.size, fb.image_point_std_m**2)
            if fb.image_point_fusion == "replace":
                mean[j], cov[j] = view.images[j], var[:, None, None] * np.eye(3)
            else:  # R_l and the CVT as two estimates of the VT, R_l discounted by its misfit
                if self.shadow is not None:  # the CVT's unsteered estimate (fusion.py)
                    q = self._shadow_reference(cvts, j, mean, cov)
                if fb.image_point_variance == "consistency":
                    pass  # q: R_l's variance against the shadow
                elif fb.image_point_variance == "innovation":
                    q = np.array([self.reflectors[l].innovation_m2 for l in view.reflector[j]])
                else:
                    q = np.array([self.reflectors[l].misfit_m2 for l in view.reflector[j]]) / 3
                var = np.maximum(var, np.where(np.isnan(q), np.inf, q))  # nan: no misfit yet
                fuse_isotropic_rows(mean, cov, j, view.images[j], var)  # in place, compiled
        self._moments = (key, (mean, cov))
        return mean, cov

    def _shadow_reference(self, cvts: CvtMap, rows: np.ndarray, mean: np.ndarray,
                          cov: np.ndarray) -> np.ndarray:
        """Put the shadows of CVT ``rows`` (K,) in place of their particle moments in ``mean``
        (C, 3), ``cov`` (C, 3, 3) (``cvt_reference = "shadow"``); returns (K,) the running
        image-point variance against each shadow [m^2] (nan: none yet, or no shadow)."""
        s = self.shadow.rows_of(cvts.ids[rows])
        has = s >= 0
        mean[rows[has]], cov[rows[has]] = self.shadow.mean[s[has]], self.shadow.cov[s[has]]
        return np.where(has, self.shadow.var[np.maximum(s, 0)], np.nan)

    def _update_shadow(self, filt, prediction: Prediction, assoc: Association) -> None:
        """``cvt_reference = "shadow"``: the shadows follow the CVT map's rows, learn from this
        step's CVT paths of vehicles anchored by their LoS (as the CVT update does), and
        measure the reliable image points against themselves (``"consistency"``)."""
        cvts, cfg = filt.cvts, self.config
        started = self.shadow.sync(cvts.ids, cvts.mean, cvts.cov, prediction.step)
        cv = assoc.to_cvt & np.isin(assoc.row, assoc.row[assoc.to_base_station])
        cv[cv] = ~started[assoc.target[cv]]  # a shadow started now holds this step already
        self.shadow.update(filt.geometry, prediction, assoc.target[cv], assoc.z[cv],
                           assoc.row[cv], cfg.update.cvt_process_std_m,
                           cfg.update.cvt_evidence_weight)
        if cfg.feedback.image_point_variance == "consistency" and cv.any():
            rows = np.unique(assoc.target[cv])
            view = self.view(cvts)
            rows = rows[view.reliable[rows]]
            self.shadow.track_variance(rows, view.images[rows],
                                       cfg.feedback.image_point_std_m**2,
                                       cfg.feedback.image_point_misfit_rate)

    def reflective_probability(self, cvts: CvtMap, antenna: np.ndarray, p_vis: np.ndarray
                               ) -> None:
        """Replace p_vis (V, 1 + C) by p_R of eq. (34) where a CVT has a live reflector."""
        if not self.rho:
            return
        refl = self.view(cvts).reflector
        j = np.flatnonzero(refl >= 0)
        if j.size == 0:
            return
        l = refl[j]
        fb = self.config.feedback
        p_r = reflective_probabilities([self.reflectors[i] for i in l], antenna,
                                       self.stations[cvts.station[j]],
                                       fb.edge_softness_m, fb.reflective_floor)
        live = np.array([self.reflectors[i].density_factor() > 0 for i in l])
        p_vis[:, 1 + j[live]] = p_r[:, live]

    # -- learning after each update (the filter's map extension) ---------------------------

    def after_update(self, filt, prediction: Prediction, assoc: Association) -> None:
        cfg, cvts = self.config, filt.cvts
        if len(cvts) == 0:
            return
        target = assoc.target
        if self.shadow is not None:
            self._update_shadow(filt, prediction, assoc)
        if prediction.every(cfg.initiation.every_steps):
            self._associate_reflectors(filt, prediction, assoc)
            if cfg.mapping.share_across_stations and len(self.stations) > 1:
                self._share_across_stations(filt, assoc, prediction.step)
            self._changed()  # rho, merged and new reflectors
        # reflecting elements of this step's paths (Sec. IV-A), per reflector
        cv = assoc.to_cvt
        if cv.any():
            refl = self.view(cvts).reflector[target[cv]]
            use = refl >= 0
            if use.any():
                rows = assoc.row[cv][use]
                veh = unique_small(rows)  # each vehicle's estimate once
                ant = filt.geometry.antenna(weighted_mean(filt.bank.x[veh], filt.bank.logw[veh])
                                            )[np.searchsorted(veh, rows)]
                rows_c = target[cv][use]
                pts, th, ph = reflecting_elements(cvts.mean[rows_c], ant,
                                                  self.stations[cvts.station[rows_c]])
                learn_many(self.reflectors, refl[use], pts, th, ph)  # eqs. (29)-(30)
                self._changed()
                filt.stats["elements"] += int(use.sum())
                if cfg.feedback.image_point_fusion == "adaptive":
                    self._track_misfit(cvts, unique_small(target[cv][use]))
                    if cfg.feedback.image_point_variance == "innovation":
                        self._track_innovation(filt, prediction, assoc)
        if prediction.every(cfg.mapping.edge_every_steps):
            for r in self.reflectors:
                r.estimate_edge()  # eqs. (31)-(32)
            self._changed()
        if cfg.feedback.sampling_strategy:
            observed = unique_small(target[cv])
            if cfg.feedback.sampling_method == "importance":
                self._importance(filt, observed, prediction.step)
            else:
                self._steer(cvts, observed)

    def _track_misfit(self, cvts: CvtMap, rows: np.ndarray) -> None:
        """m_l <- (1 - a) m_l + a |R_l - mean of CVT row|^2 for the CVT rows (K,) associated
        at this step that have a reflector (``image_point_fusion = "adaptive"``)."""
        refl = self.view(cvts).reflector[rows]
        rows, refl = rows[refl >= 0], refl[refl >= 0]
        if rows.size == 0:
            return
        d2 = np.sum((self.cvt_images(cvts, rows, refl) - cvts.mean[rows]) ** 2, axis=1)
        a = self.config.feedback.image_point_misfit_rate
        for l, v in zip(refl.tolist(), d2.tolist()):
            r = self.reflectors[l]
            r.misfit_m2 = v if np.isnan(r.misfit_m2) else (1 - a) * r.misfit_m2 + a * v

    def _track_innovation(self, filt, prediction: Prediction, assoc: Association) -> None:
        """q_l <- (1 - a) q_l + a mean(ToA innovation excess) over this step's paths of CVTs
        with a reliable reflector, the paths predicted from R_l (a prior to this update), from
        the vehicles whose own ToA uncertainty g' P g is within sigma_ToA^2 (a newcomer's
        metres of uncertainty would drown the centimetres sought)."""
        cv = assoc.to_cvt
        view = self.view(filt.cvts)
        t = assoc.target[cv]
        ok = view.reliable[t]
        if not ok.any():
            return
        rows, t = assoc.row[cv][ok], t[ok]
        excess, own = toa_innovation_excess(view.images[t], prediction.mean[rows],
                                            prediction.cov[rows], assoc.z[cv][ok, 0],
                                            filt.geometry.antenna_height_m, self.sigma_toa_m)
        sharp = own <= self.sigma_toa_m**2
        refl, excess = view.reflector[t][sharp], excess[sharp]
        a = self.config.feedback.image_point_misfit_rate
        for l in np.unique(refl).tolist():
            v = float(np.mean(excess[refl == l]))
            r = self.reflectors[l]
            r.innovation_m2 = v if np.isnan(r.innovation_m2) else (1 - a) * r.innovation_m2 + a * v

    def _associate_reflectors(self, filt, prediction: Prediction, assoc: Association) -> None:
        """Reflector-CVT association by BP (Sec. III-B, eqs. 17-22); new reflectors.

        A reflector is one plane for every base station: it is associated with at most one
        CVT *of each base station* (eq. 22 per station), that CVT compared with the image of
        its own station."""
        cfg, cvts = self.config, filt.cvts
        mature = np.flatnonzero((cvts.n_obs >= cfg.mapping.reflector_min_observations)
                                & (cvts.mean[:, 2] > 0.0))  # below ground: ground-type, rho=0
        if mature.size == 0:
            return
        merge_m = cfg.deletion.merge_distance_m
        station = cvts.station[mature]
        if self.reflectors:
            images = self.images()[station]  # (C, L, 3): R_l (eq. 4) of each CVT's station
            d2 = np.sum((cvts.mean[mature][:, None] - images) ** 2, axis=-1)
            var = cfg.mapping.reflector_sigma_m**2 + np.trace(
                cvts.cov[mature], axis1=1, axis2=2)[:, None] / 3
            # xi(gamma_l = n) of eqs. (18)-(19): Gaussian similarity of the CVT and the image
            # point, against a new-reflector density of 1e-3 per m^3
            beta = np.exp(-0.5 * d2 / var) / (2 * np.pi * var) ** 1.5 * 1e3  # (C, L)
            eta0 = np.ones(len(mature))  # eta(rho_n = 0): no reflective evidence
            if cfg.feedback.reflective_probability:
                eta0 = self._no_reflector_belief(filt, prediction, mature,
                                                 np.argmax(beta, axis=1), assoc)
            rho: dict[int, int] = {}
            for s in np.unique(station):
                k = np.flatnonzero(station == s)
                prob, _ = bp_association(beta[k], eta0[k])  # (L, C_s + 1), eq. (21)
                best = most_probable_association(prob)  # eq. (22), one CVT per reflector
                rho.update({int(cvts.ids[mature[k[n - 1]]]): l
                            for l, n in enumerate(best) if n > 0})
            # CVTs started from a reflector for another station keep their link until they
            # are mature enough to be associated like any other
            alive = set(cvts.ids.tolist())
            self.spawned &= alive
            taken = {(l, int(cvts.station[i])) for i, c in enumerate(cvts.ids.tolist())
                     if (l := rho.get(c)) is not None}
            mature_ids = set(cvts.ids[mature].tolist())
            for c in sorted(self.spawned - mature_ids):
                l, row = self.rho.get(c), int(np.searchsorted(cvts.ids, c))
                if l is not None and (l, int(cvts.station[row])) not in taken:
                    rho[c] = l
            self.rho = rho
        self._merge_reflectors(merge_m)
        # mature CVTs that no reflector explains found one, unless a reflector's image (of the
        # map before this pass) is within merge_m (taken by a closer CVT: no duplicate)
        free = np.array([int(c) not in self.rho for c in cvts.ids[mature].tolist()], dtype=bool)
        if self.reflectors and free.any():
            images = self.images()[station[free]]  # (F, L, 3)
            near = np.linalg.norm(images - cvts.mean[mature[free]][:, None], axis=-1)
            free[np.flatnonzero(free)[np.min(near, axis=1) < merge_m]] = False
        for n in mature[free].tolist():
            s = int(cvts.station[n])
            self.reflectors.append(Reflector.from_cvt(cvts.mean[n], self.stations[s],
                                                      cfg.mapping, self.offset_scale, station=s))
            self.rho[int(cvts.ids[n])] = len(self.reflectors) - 1
            self._geometry += 1
            filt.stats["reflectors"] += 1

    def _share_across_stations(self, filt, assoc: Association, step: int) -> None:
        """One facade, every base station (``mapping.share_across_stations``): new CVTs at the
        image points of reliable reflectors for the stations that their observers hear and
        that have no CVT of the reflector yet."""
        cvts = filt.cvts
        cv = assoc.to_cvt
        if not cv.any():
            return
        view = self.view(cvts)
        rel = view.reliable[assoc.target[cv]]
        if not rel.any():
            return
        seen = set(zip(assoc.row[cv][rel].tolist(), view.reflector[assoc.target[cv]][rel].tolist()))
        los = assoc.to_base_station
        hears: dict[int, set[int]] = {}
        for v, s in zip(assoc.row[los].tolist(), assoc.station[los].tolist()):
            hears.setdefault(v, set()).add(s)
        linked = {(l, int(cvts.station[i])) for i, c in enumerate(cvts.ids.tolist())
                  if (l := self.rho.get(c)) is not None}
        need = sorted({(l, s) for v, l in seen for s in hears.get(v, ()) if (l, s) not in linked})
        if not need:
            return
        images = self.images()
        merge_m, sigma = self.config.deletion.merge_distance_m, self.config.mapping.reflector_sigma_m
        for l, s in need:
            img = images[s, l]
            mine = cvts.station == s
            if mine.any() and np.min(np.linalg.norm(cvts.mean[mine] - img, axis=1)) < merge_m:
                continue  # that station's CVT is there already: the association links it
            cvts.add(img + sigma * self.rng.standard_normal((cvts.n_particles, 3)),
                     step, None, 0, station=s)
            cid = int(cvts.ids[-1])
            self.rho[cid] = l
            self.spawned.add(cid)
            filt.stats["cvts_shared"] += 1

    def _no_reflector_belief(self, filt, prediction: Prediction, mature: np.ndarray,
                             candidate: np.ndarray, assoc: Association) -> np.ndarray:
        """eta(rho_n = 0) of eq. (20) for the mature CVT rows (C,).

        The probability that CVT n's observations are not a reflection off its candidate
        reflector l (``candidate`` (C,), the one whose image point is closest in eq. 18):
        p_O = 1 - p_d p_R(x_m; R_l) (eq. 34) averaged over the vehicles m that observed n at
        this step (the integral over z of eq. 20 is 1), floored at 0.01 so that a reflective
        region alone cannot link a CVT far from the image point. 1 for CVTs not observed now.
        """
        out = np.ones(len(mature))
        where = np.full(len(filt.cvts), -1)
        where[mature] = np.arange(len(mature))
        obs = assoc.to_cvt
        k = where[assoc.target[obs]]
        seen = k >= 0
        if not seen.any():
            return out
        k, rows = k[seen], assoc.row[obs][seen]
        fb = self.config.feedback
        antenna = filt.geometry.antenna(prediction.mean[rows])
        station = filt.cvts.station[mature[k]]
        p_r = np.empty(len(k))
        for s in np.unique(station):  # eq. (34), with the image of each CVT's base station
            m = np.flatnonzero(station == s)
            p_r[m] = reflective_probabilities(self.reflectors, antenna[m], self.stations[s],
                                              fb.edge_softness_m, fb.reflective_floor
                                              )[np.arange(m.size), candidate[k[m]]]
        p_o = np.bincount(k, weights=1.0 - self.p_d * p_r, minlength=len(mature))
        count = np.bincount(k, minlength=len(mature))
        has = count > 0
        out[has] = np.maximum(p_o[has] / count[has], 0.01)
        return out

    def _merge_reflectors(self, distance_m: float) -> None:
        """Reflectors whose image points (of the first one's base station) converged within
        ``distance_m`` are one surface: keep the one with more elements (CVT links to the
        other move to it).

        Greedy in list order: reflector i is compared with every later one at once (the
        cached image points), and after a merge with the rest from the merged position on."""
        if len(self.reflectors) < 2:
            return
        images = self.images()  # (S, L, 3), the reflectors' original order
        refl = list(self.reflectors)  # originals; ``idx`` maps positions to them
        station = np.array([r.station for r in refl])
        idx = list(range(len(refl)))
        merged = False
        i = 0
        while i < len(idx):
            j = i + 1
            while j < len(idx):
                img = images[station[idx[i]], idx[i]]
                d = np.linalg.norm(images[station[idx[i]], idx[j:]] - img, axis=1)
                hit = np.flatnonzero(d < distance_m)
                if hit.size == 0:
                    break
                j += int(hit[0])
                keep, drop = (i, j) if refl[idx[i]].count >= refl[idx[j]].count else (j, i)
                refl[idx[keep]].count += refl[idx[drop]].count
                idx[i] = idx[keep]
                del idx[j]
                self.rho = {c: (i if l in (i, j) else (l - 1 if l > j else l))
                            for c, l in self.rho.items()}
                merged = True
            i += 1
        if merged:
            self.reflectors = [refl[k] for k in idx]
            self._geometry += 1

    def _steer(self, cvts: CvtMap, cvt_rows: np.ndarray) -> None:
        """The sampling strategy (eqs. 23-24) on the observed CVTs with a reliable reflector."""
        fb = self.config.feedback
        view = self.view(cvts)
        rows = cvt_rows[view.reliable[cvt_rows]]
        if rows.size == 0:
            return
        cvts.x[rows], cvts.logw[rows] = steer_particles(
            cvts.x[rows], cvts.logw[rows], view.images[rows], self.config.mapping.reflector_sigma_m,
            fb.crossover_alpha, fb.mutation_probability, self.rng)
        cvts.refresh(rows)

    def image_variance(self, refl: np.ndarray) -> np.ndarray:
        """(K,) R_l's per-axis variance [m^2] for reflectors ``refl`` (K,): max(image_point_std_m^2,
        the ``image_point_variance`` evidence); inf while there is no evidence yet."""
        fb = self.config.feedback
        if fb.image_point_variance == "innovation":
            q = np.array([self.reflectors[l].innovation_m2 for l in refl.tolist()])
        else:
            q = np.array([self.reflectors[l].misfit_m2 for l in refl.tolist()]) / 3
        return np.maximum(fb.image_point_std_m**2, np.nan_to_num(q, nan=np.inf))

    def _importance(self, filt, cvt_rows: np.ndarray, step: int) -> None:
        """The sampling strategy as a consistent importance step (``sampling_method =
        "importance"``): on the CVT rows observed at this step, replace the image-point message
        their particles hold (decayed by the random walk since it was applied) by the current
        one, N(R_l, v_l I) with v_l R_l's own variance (eq. 23), and resample the degenerate
        ones (eq. 24). A CVT whose reflector is no longer reliable, or another, has its old
        message divided out."""
        cvts, cfg = filt.cvts, self.config
        alive = set(cvts.ids.tolist())
        self.messages = {c: m for c, m in self.messages.items() if c in alive}
        if cvt_rows.size == 0:
            return
        view = self.view(cvts)
        ids = cvts.ids[cvt_rows]
        held = np.array([c in self.messages for c in ids.tolist()], dtype=bool)
        rel = view.reliable[cvt_rows]
        rows = cvt_rows[rel | held]
        if rows.size == 0:
            return
        k = rows.size
        images, prec = np.zeros((k, 3)), np.zeros(k)
        old_images, old_prec = np.zeros((k, 3)), np.zeros(k)
        q2 = cfg.update.cvt_process_std_m**2
        j = np.flatnonzero(view.reliable[rows])
        if j.size:
            images[j] = view.images[rows[j]]
            prec[j] = 1.0 / self.image_variance(view.reflector[rows[j]])
        for i, c in enumerate(cvts.ids[rows].tolist()):
            m = self.messages.get(c)
            if m is not None:  # the random walk forgets the message as it forgets the rest
                old_images[i] = m[1]
                old_prec[i] = 1.0 / (1.0 / m[2] + q2 * max(step - m[3], 0))
        # a message can only be divided out of a belief that holds it: keep the cavity proper
        cvt_prec = 3.0 / np.trace(cvts.cov[rows], axis1=1, axis2=2)
        old_prec = np.minimum(old_prec, 0.9 * (cvt_prec + prec))
        inc = image_message_increment(cvts.x[rows], images, prec, old_images, old_prec)
        rs = cfg.resampling
        cvts.x[rows], cvts.logw[rows] = reweight_resample(
            cvts.x[rows], cvts.logw[rows], inc, rs.ess_threshold, rs.cvt_bandwidth,
            rs.cvt_jitter_m, self.rng)
        cvts.refresh(rows)
        for i, c in enumerate(cvts.ids[rows].tolist()):
            if prec[i] > 0:
                self.messages[c] = (int(view.reflector[rows[i]]), images[i].copy(),
                                    float(prec[i]), step)
            else:
                self.messages.pop(c, None)

    # -- output ------------------------------------------------------------------------------

    def surfaces(self) -> list[dict]:
        """``map.json`` surface entries of the reflectors that learned from any element."""
        return [{"id": f"reflector{l}", "normal": [float(v) for v in r.normal],
                 "offset": r.offset, "edge": [[float(v) for v in p] for p in r.edge],
                 "image_point": [float(v) for v in r.image_point(self.stations[r.station])],
                 "elements": int(r.count)}
                for l, r in enumerate(self.reflectors) if r.count > 0]
